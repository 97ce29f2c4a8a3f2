#pragma once
// Symplectic Euler, position first:
//   x' = x + h v,  v' = v + h a(t + h, x', v).
// Order 1, symplectic for position-only forces (the adjoint of the velocity-
// first variant). On the harmonic oscillator it conserves
// v^2 + w^2 x^2 + h w^2 x v exactly. Velocity-dependent forces are seen at
// (x', v): still order 1.

#include <odeval/core/integrator.hpp>

namespace odeval {

class SymplecticEulerX final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"symplectic-euler-x", 1, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    a_.resize(3, s.size());
    s.x() += h * s.v();
    accelerations(system, t + h, s.x(), s.v(), a_);
    s.v() += h * a_;
  }

 private:
  Matrix3X a_;
};

}  // namespace odeval

#pragma once
// Symplectic Euler, position first:
//   x' = x + h v,  v' = v + h a(t + h, x', v).
// Order 1, symplectic for position-only forces (the adjoint of the velocity-
// first variant). On the harmonic oscillator it conserves
// v^2 + w^2 x^2 + h w^2 x v exactly. Velocity-dependent forces are seen at
// (x', v): still order 1.

#include <odeval/core/integrator.hpp>

namespace odeval {

template <class S>
class BasicSymplecticEulerX final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  [[nodiscard]] IntegratorTraits traits() const override { return {"symplectic-euler-x", 1, 1, true}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    a_.resize(3, s.size());
    s.x() += h * s.v();
    this->accelerations(system, t + h, s.x(), s.v(), a_);
    s.v() += h * a_;
  }

 private:
  typename Shapes<S>::Matrix3X a_;
};

using SymplecticEulerX = BasicSymplecticEulerX<Real>;

}  // namespace odeval

#pragma once
// Explicit (forward) Euler:  x' = x + h v,  v' = v + h a(t, x, v).
// Order 1, not symplectic. On the harmonic oscillator it multiplies the energy
// by exactly (1 + h^2 w^2) per step: unstable for every h > 0.
// Velocity-dependent forces are seen at (x, v): still order 1.

#include <odeval/core/integrator.hpp>

namespace odeval {

template <class S>
class BasicExplicitEuler final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  [[nodiscard]] IntegratorTraits traits() const override { return {"explicit-euler", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    a_.resize(3, s.size());
    this->accelerations(system, t, s.x(), s.v(), a_);
    s.x() += h * s.v();
    s.v() += h * a_;
  }

 private:
  typename Shapes<S>::Matrix3X a_;
};

using ExplicitEuler = BasicExplicitEuler<Real>;

}  // namespace odeval

#pragma once
// Symplectic Euler, velocity first (the course's simulation loop):
//   v' = v + h a(t, x, v),  x' = x + h v'.
// Order 1, symplectic for position-only forces. On the harmonic oscillator it
// conserves v^2 + w^2 x^2 - h w^2 x v exactly; stable for h w < 2.
// Velocity-dependent forces are seen at (x, v): still order 1.

#include <odeval/core/integrator.hpp>

namespace odeval {

template <class S>
class BasicSymplecticEuler final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  [[nodiscard]] IntegratorTraits traits() const override { return {"symplectic-euler", 1, 1, true}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    a_.resize(3, s.size());
    this->accelerations(system, t, s.x(), s.v(), a_);
    // Both updates in one pass over the 3N components (a State is x then v,
    // contiguous); the same arithmetic as s.v() += h a; s.x() += h s.v().
    const Index m = 3 * s.size();
    S* __restrict x = s.data().data();
    S* __restrict v = x + m;
    const S* __restrict a = a_.data();
    for (Index k = 0; k < m; ++k) {
      v[k] += h * a[k];
      x[k] += h * v[k];
    }
  }

 private:
  typename Shapes<S>::Matrix3X a_;
};

using SymplecticEuler = BasicSymplecticEuler<Real>;

}  // namespace odeval

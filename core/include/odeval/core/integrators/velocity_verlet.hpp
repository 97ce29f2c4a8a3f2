#pragma once
// Velocity (Stormer-)Verlet: kick h/2, drift h, kick h/2 (see verlet_kernel.hpp).
// Order 2, symplectic and time-symmetric for position-only forces; stable for
// h w < 2 on the oscillator; exact on a constant force (quadratic path).
// Velocity-dependent forces are seen with an explicit kick: order 1.

#include <odeval/core/integrators/verlet_kernel.hpp>

namespace odeval {

template <class S>
class BasicVelocityVerlet final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  [[nodiscard]] IntegratorTraits traits() const override { return {"velocity-verlet", 2, 1, true}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    kernel_.step(system, s, t, h,
                 [&](S ti, ConstPoints x, ConstPoints v, Points a) { this->accelerations(system, ti, x, v, a); });
  }

  void reset() override { kernel_.reset(); }

 private:
  BasicVerletKernel<S> kernel_;
};

using VelocityVerlet = BasicVelocityVerlet<Real>;

}  // namespace odeval

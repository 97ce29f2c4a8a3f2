#pragma once
// Velocity (Stormer-)Verlet: kick h/2, drift h, kick h/2 (see verlet_kernel.hpp).
// Order 2, symplectic and time-symmetric for position-only forces; stable for
// h w < 2 on the oscillator; exact on a constant force (quadratic path).
// Velocity-dependent forces are seen with an explicit kick: order 1.

#include <odeval/core/integrators/verlet_kernel.hpp>

namespace odeval {

class VelocityVerlet final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"velocity-verlet", 2, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    kernel_.step(system, s, t, h,
                 [&](Real ti, ConstPoints x, ConstPoints v, Points a) { accelerations(system, ti, x, v, a); });
  }

  void reset() override { kernel_.reset(); }

 private:
  VerletKernel kernel_;
};

}  // namespace odeval

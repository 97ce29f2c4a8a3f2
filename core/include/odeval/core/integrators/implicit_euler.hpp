#pragma once
// Backward Euler: x1 = x0 + h v1, v1 = v0 + h a(x1, v1, t + h), solved by
// Newton's method with the analytic force Jacobian (newton_velocity_step.hpp).
// Order 1; L-stable, so stable for every h on a linear spring network, but it
// damps: on an undamped oscillator the energy decreases every step, by the
// factor 1 / (1 + (h w)^2).

#include <odeval/core/integrators/newton_velocity_step.hpp>

namespace odeval {

class ImplicitEuler final : public NewtonVelocityStep {
 public:
  explicit ImplicitEuler(NewtonOptions options = {}) : NewtonVelocityStep(options) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-euler", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    solve_velocity_change(system, s, t, h, {1, 1, 1, 1});
    s.v() += dv();
    s.x() += h * s.v();
  }
};

}  // namespace odeval

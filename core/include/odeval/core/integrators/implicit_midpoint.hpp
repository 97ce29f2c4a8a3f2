#pragma once
// The implicit midpoint rule: X1 = X0 + h F((X0 + X1) / 2, t + h / 2) on
// X = (x, v), solved by Newton's method for the velocity change dv:
// the midpoint is (x0 + h (v0 + dv / 2) / 2, v0 + dv / 2), and
// x1 = x0 + h (v0 + dv / 2).
// Order 2 for any smooth force (damped too); symplectic, symmetric and
// A-stable. It conserves every quadratic invariant exactly, so on a linear
// undamped oscillator the energy is constant up to the Newton tolerance and
// rounding.

#include <odeval/core/integrators/newton_velocity_step.hpp>

namespace odeval {

class ImplicitMidpoint final : public NewtonVelocityStep {
 public:
  explicit ImplicitMidpoint(NewtonOptions options = {}) : NewtonVelocityStep(options) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-midpoint", 2, 2, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    solve_velocity_change(system, s, t, h, {Real{0.5}, Real{0.25}, Real{0.5}, Real{0.5}});
    s.x() += h * (s.v() + Real{0.5} * dv());
    s.v() += dv();
  }
};

}  // namespace odeval

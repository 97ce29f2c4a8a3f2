#pragma once
// The linearised backward Euler step of Baraff and Witkin (Large Steps in
// Cloth Simulation, SIGGRAPH 1998, section 4.1), what cloth codes run: one
// linear solve per step instead of a Newton iteration. The force is expanded
// about the start of the step,
//     f(x0 + dx, v0 + dv) ~ f0 + K dx + D dv,  dx = h (v0 + dv),
// giving (I - h W D - h^2 W K) dv = h W (f0 + h K v0) with K, D and f0 at
// (x0, v0, t); then v1 = v0 + dv, x1 = x0 + h v1.
// K is the definite part of the spring Jacobian (compressed springs'
// negative transverse stiffness dropped), as in cloth codes: with the exact
// one a stiff cloth at its frame time blows up within a few frames.
// Order 1 (it agrees with backward Euler to O(h^2) per step); stable for every
// h on a linear spring network, where it is backward Euler exactly.

#include <odeval/core/integrators/newton_velocity_step.hpp>

namespace odeval {

class ImplicitEulerLinear final : public NewtonVelocityStep {
 public:
  ImplicitEulerLinear() : NewtonVelocityStep({}) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-euler-linear", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    predict_velocity_change(system, s, t, h, {1, 1, 1, 1});
    s.v() += dv();
    s.x() += h * s.v();
  }
};

}  // namespace odeval

#pragma once
// The linearised backward Euler step of Baraff and Witkin (Large Steps in
// Cloth Simulation, SIGGRAPH 1998, section 4.1), what cloth codes run: one
// linear solve per step instead of a Newton iteration. The force is expanded
// about the start of the step,
//     f(x0 + dx, v0 + dv) ~ f0 + K dx + D dv,  dx = h (v0 + dv),
// giving (I - h W D - h^2 W K) dv = h W (f0 + h K v0) with K, D and f0 at
// (x0, v0, t); then v1 = v0 + dv, x1 = x0 + h v1.
// Order 1 (it agrees with backward Euler to O(h^2) per step); stable for every
// h on a linear spring network, where it is backward Euler exactly.

#include <odeval/core/integrators/newton_velocity_step.hpp>

namespace odeval {

class ImplicitEulerLinear final : public NewtonVelocityStep {
 public:
  ImplicitEulerLinear() : NewtonVelocityStep({}) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-euler-linear", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    const Index n = s.size();
    State& at = stage();
    at.resize(n);
    at.x() = s.x();
    at.v() = s.v();
    Matrix3X& a = scratch();
    Matrix3X& rhs = dv();
    a.resize(3, n);
    rhs.resize(3, n);
    accelerations(system, t, s.x(), s.v(), a);
    // rhs = h a0 + h^2 W K v0; the product is a second pass over the Jacobian.
    count_jacobian();
    PositionJacobianProduct kv(system, s.v(), rhs);
    system.add_jacobian(t, at, kv);
    rhs = h * a + (h * h) * rhs;
    jacobian(system, t, h, h * h);
    Matrix3X& change = update();
    change.resize(3, n);
    if (!matrix().solve(rhs, change)) fail(t, h, matrix().why());
    s.v() += change;
    s.x() += h * s.v();
  }
};

}  // namespace odeval

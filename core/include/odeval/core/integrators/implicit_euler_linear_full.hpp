#pragma once
// Baraff and Witkin's linearised backward Euler step with their full force
// Jacobian (Large Steps in Cloth Simulation, SIGGRAPH 1998, section 4.1):
// the step of implicit_euler_linear.hpp,
//     (I - h W D - h^2 W K) dv = h W (f0 + h K v0),
//     v1 = v0 + dv,  x1 = x0 + h v1,
// with K = df/dx exact: a compressed spring's negative transverse stiffness
// and the damper's position derivative kept. implicit-euler-linear uses the
// definite part instead (Choi and Ko, Stable but Responsive Cloth, SIGGRAPH
// 2002); this is the step of a code that follows Baraff and Witkin to the
// letter, for comparing with one.
// The matrix is then neither symmetric (W, and the dampers' df/dx) nor, under
// compression, definite, so it is solved by a method that needs neither
// (step_matrix.hpp): partial-pivoting LU (dense, or sparse for large strongly
// coupled networks) or BiCGSTAB where J is close to I; never the LDL^T that
// the definite part allows.
// Order 1; on a linear spring network both variants are backward Euler
// exactly. Double only, as StepMatrix is.

#include <odeval/core/integrators/newton_velocity_step.hpp>

namespace odeval {

class ImplicitEulerLinearFull final : public NewtonVelocityStep {
 public:
  ImplicitEulerLinearFull() : NewtonVelocityStep(full_jacobian()) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-euler-linear-full", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    predict_velocity_change(system, s, t, h, {1, 1, 1, 1});
    s.v() += dv();
    s.x() += h * s.v();
  }

 private:
  static NewtonOptions full_jacobian() {
    NewtonOptions o;
    o.definite_jacobian = false;
    return o;
  }
};

}  // namespace odeval

#pragma once
// Classical Runge-Kutta on the first-order form y = (x, v), y' = (v, a):
//   k1 = f(t, y), k2 = f(t + h/2, y + h/2 k1), k3 = f(t + h/2, y + h/2 k2),
//   k4 = f(t + h, y + h k3),   y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4).
// Order 4 for any smooth force, velocity-dependent or not; not symplectic
// (slow secular energy drift); stable for h w < 2 sqrt(2) on the oscillator.
// Four evaluations per step.

#include <odeval/core/integrator.hpp>

namespace odeval {

class RungeKutta4 final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"rk4", 4, 4, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    const Index n = s.size();
    stage_.resize(n);
    sum_.resize(n);
    a_.resize(3, n);
    auto x = s.x();
    auto v = s.v();
    auto xs = stage_.x();
    auto vs = stage_.v();
    auto sx = sum_.x();  // k1 + 2 k2 + 2 k3 + k4, position part
    auto sv = sum_.v();  // the same, velocity part

    accelerations(system, t, x, v, a_);  // k1
    sx = v;
    sv = a_;
    xs = x + (h / 2) * v;
    vs = v + (h / 2) * a_;
    accelerations(system, t + h / 2, xs, vs, a_);  // k2 = (vs, a)
    sx += 2 * vs;
    sv += 2 * a_;
    xs = x + (h / 2) * vs;  // uses k2's velocity before vs is overwritten
    vs = v + (h / 2) * a_;
    accelerations(system, t + h / 2, xs, vs, a_);  // k3
    sx += 2 * vs;
    sv += 2 * a_;
    xs = x + h * vs;
    vs = v + h * a_;
    accelerations(system, t + h, xs, vs, a_);  // k4
    sx += vs;
    sv += a_;
    x += (h / 6) * sx;
    v += (h / 6) * sv;
  }

 private:
  State stage_;
  State sum_;
  Matrix3X a_;
};

}  // namespace odeval

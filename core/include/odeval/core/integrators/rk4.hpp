#pragma once
// Classical Runge-Kutta on the first-order form y = (x, v), y' = (v, a):
//   k1 = f(t, y), k2 = f(t + h/2, y + h/2 k1), k3 = f(t + h/2, y + h/2 k2),
//   k4 = f(t + h, y + h k3),   y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4).
// Order 4 for any smooth force, velocity-dependent or not; not symplectic
// (slow secular energy drift); stable for h w < 2 sqrt(2) on the oscillator.
// Four evaluations per step.

#include <odeval/core/integrator.hpp>

namespace odeval {

template <class S>
class BasicRungeKutta4 final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  [[nodiscard]] IntegratorTraits traits() const override { return {"rk4", 4, 4, false}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    const Index n = s.size();
    stage_.resize(n);
    sum_.resize(n);
    a_.resize(3, n);
    // The stage updates run as one fused loop between force evaluations
    // over the 3N components (a State is x then v, contiguous): written as
    // separate vector expressions they cost sixteen passes over memory a
    // step, which on a 256 x 256 cloth cost more than the arithmetic.
    const Index m = 3 * n;
    // Seven distinct buffers: __restrict lets the compiler vectorise the
    // loops without run-time alias checks.
    S* __restrict x = s.data().data();
    S* __restrict v = x + m;
    S* __restrict xs = stage_.data().data();
    S* __restrict vs = xs + m;
    S* __restrict sx = sum_.data().data();  // k1 + 2 k2 + 2 k3 + k4, position part
    S* __restrict sv = sx + m;              // the same, velocity part
    const S* __restrict a = a_.data();
    const S h2 = h / 2;

    this->accelerations(system, t, s.x(), s.v(), a_);  // k1 = (v, a)
    for (Index k = 0; k < m; ++k) {
      sx[k] = v[k];
      sv[k] = a[k];
      xs[k] = x[k] + h2 * v[k];
      vs[k] = v[k] + h2 * a[k];
    }
    this->accelerations(system, t + h2, stage_.x(), stage_.v(), a_);  // k2 = (vs, a)
    for (Index k = 0; k < m; ++k) {
      sx[k] += 2 * vs[k];
      sv[k] += 2 * a[k];
      xs[k] = x[k] + h2 * vs[k];  // k2's velocity, before vs is overwritten
      vs[k] = v[k] + h2 * a[k];
    }
    this->accelerations(system, t + h2, stage_.x(), stage_.v(), a_);  // k3
    for (Index k = 0; k < m; ++k) {
      sx[k] += 2 * vs[k];
      sv[k] += 2 * a[k];
      xs[k] = x[k] + h * vs[k];
      vs[k] = v[k] + h * a[k];
    }
    this->accelerations(system, t + h, stage_.x(), stage_.v(), a_);  // k4
    const S h6 = h / 6;
    for (Index k = 0; k < m; ++k) {
      x[k] += h6 * (sx[k] + vs[k]);
      v[k] += h6 * (sv[k] + a[k]);
    }
  }

 private:
  State stage_;
  State sum_;
  typename Shapes<S>::Matrix3X a_;
};

using RungeKutta4 = BasicRungeKutta4<Real>;

}  // namespace odeval

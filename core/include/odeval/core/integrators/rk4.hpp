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
    S* x = s.data().data();
    S* xs = stage_.data().data();
    S* sx = sum_.data().data();  // k1 + 2 k2 + 2 k3 + k4: position part, then velocity part
    const S* a = a_.data();
    const S h2 = h / 2;

    this->accelerations(system, t, s.x(), s.v(), a_);  // k1 = (v, a)
    first_stage(m, h2, x, x + m, a, xs, xs + m, sx, sx + m);
    this->accelerations(system, t + h2, stage_.x(), stage_.v(), a_);  // k2 = (vs, a)
    middle_stage(m, h2, x, x + m, a, xs, xs + m, sx, sx + m);
    this->accelerations(system, t + h2, stage_.x(), stage_.v(), a_);  // k3
    middle_stage(m, h, x, x + m, a, xs, xs + m, sx, sx + m);
    this->accelerations(system, t + h, stage_.x(), stage_.v(), a_);  // k4
    last_stage(m, h / 6, a, xs + m, sx, sx + m, x, x + m);
  }

 private:
  // The fused loops. Within one call the seven arrays are distinct (the
  // state's and stage's halves, the sums, the accelerations) and no other
  // path reads or writes them while it runs, so __restrict on the parameters
  // is true, and lets the compiler vectorise without run-time alias checks.
  // (On pointers declared in step() it would not be: accelerations() reads
  // and writes the same buffers through the states and a_.)

  // After k1 = (v, a): the sum starts at k1, the stage is y + c k1.
  static void first_stage(Index m, S c, const S* __restrict x, const S* __restrict v, const S* __restrict a,
                          S* __restrict xs, S* __restrict vs, S* __restrict sx, S* __restrict sv) {
    for (Index k = 0; k < m; ++k) {
      sx[k] = v[k];
      sv[k] = a[k];
      xs[k] = x[k] + c * v[k];
      vs[k] = v[k] + c * a[k];
    }
  }

  // After k2 or k3 = (vs, a): the sum gains 2 k, the stage becomes y + c k.
  static void middle_stage(Index m, S c, const S* __restrict x, const S* __restrict v, const S* __restrict a,
                           S* __restrict xs, S* __restrict vs, S* __restrict sx, S* __restrict sv) {
    for (Index k = 0; k < m; ++k) {
      sx[k] += 2 * vs[k];
      sv[k] += 2 * a[k];
      xs[k] = x[k] + c * vs[k];  // the stage's velocity, before vs is overwritten
      vs[k] = v[k] + c * a[k];
    }
  }

  // After k4 = (vs, a): y += h/6 (k1 + 2 k2 + 2 k3 + k4), c = h/6.
  static void last_stage(Index m, S c, const S* __restrict a, const S* __restrict vs, const S* __restrict sx,
                         const S* __restrict sv, S* __restrict x, S* __restrict v) {
    for (Index k = 0; k < m; ++k) {
      x[k] += c * (sx[k] + vs[k]);
      v[k] += c * (sv[k] + a[k]);
    }
  }

  State stage_;
  State sum_;
  typename Shapes<S>::Matrix3X a_;
};

using RungeKutta4 = BasicRungeKutta4<Real>;

}  // namespace odeval

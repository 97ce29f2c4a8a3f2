#pragma once
// Forest-Ruth (Yoshida's triple jump): three velocity Verlet steps of
// w1 h, w0 h, w1 h with
//   w1 = 1 / (2 - 2^{1/3}),  w0 = -2^{1/3} / (2 - 2^{1/3})   (2 w1 + w0 = 1).
// Order 4, symplectic and time-symmetric for position-only forces; stable for
// h w < 1.5735 on the oscillator. Three evaluations per step (the last of each
// substep is reused). Velocity-dependent forces break the symmetry the
// composition relies on: order 1.

#include <odeval/core/integrators/verlet_kernel.hpp>

namespace odeval {

template <class S>
class BasicForestRuth final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;

  // 2^{1/3} to 20 digits (std::cbrt is not constexpr), rounded once to S.
  static constexpr S kCbrt2 = S(1.2599210498948731648L);
  static constexpr S kW1 = 1 / (2 - kCbrt2);
  static constexpr S kW0 = -kCbrt2 / (2 - kCbrt2);

  [[nodiscard]] IntegratorTraits traits() const override { return {"forest-ruth", 4, 1, true}; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    auto evaluate = [&](S ti, ConstPoints x, ConstPoints v, Points a) { this->accelerations(system, ti, x, v, a); };
    kernel_.step(system, s, t, kW1 * h, evaluate);
    kernel_.step(system, s, t + kW1 * h, kW0 * h, evaluate);
    kernel_.step(system, s, t + (kW1 + kW0) * h, kW1 * h, evaluate);
  }

  void reset() override { kernel_.reset(); }

 private:
  BasicVerletKernel<S> kernel_;
};

using ForestRuth = BasicForestRuth<Real>;

}  // namespace odeval

#pragma once
// The fixed-step driver: n steps of size h from t0.
//
// Time is recomputed as t0 + k h at every step rather than accumulated with
// t += h, whose roundoff grows with the step count and would shift the output
// times of a fine ladder away from those of a coarse one.
// A step that leaves a non-finite value in the state stops the run and is
// reported with its time: divergence is a result, not a NaN downstream. So
// is a step that fails (StepFailure: an implicit method's Newton iteration),
// with its message.

#include <odeval/core/integrator.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace odeval {

// How n fixed steps of size h cover [t0, t_end]: n = (t_end - t0) / h when
// h divides the span (to 1e-9 of a step: a decimal span over a decimal step
// is rarely an exact integer in binary), otherwise the nearest whole number
// of steps, which ends off t_end by `miss` (|miss| <= h / 2). `end` is
// t0 + n h, the time the driver reports after the last step.
struct StepPlan {
  std::int64_t steps = 0;
  Real end = 0;
  Real miss = 0;  // end - t_end; 0 when h divides the span
};

[[nodiscard]] inline StepPlan plan_steps(Real t0, Real t_end, Real h) {
  const Real ratio = (t_end - t0) / h;
  StepPlan plan;
  plan.steps = std::llround(ratio);
  plan.end = t0 + static_cast<Real>(plan.steps) * h;
  if (std::abs(ratio - static_cast<Real>(plan.steps)) > 1e-9) plan.miss = plan.end - t_end;
  return plan;
}

// The number of steps of size h in `span` when h divides it (plan_steps'
// rule), else 0: the one test of "h divides the span" every study uses.
[[nodiscard]] inline std::int64_t dividing_steps(Real span, Real h) {
  const StepPlan plan = plan_steps(0, span, h);
  return plan.steps >= 1 && plan.miss == 0 ? plan.steps : 0;
}

// The whole steps of size h from t0 that end at or before t_end, by the same
// rule: plan_steps' count where h divides the span, else the floor of
// (t_end - t0) / h (0 for a span shorter than h).
[[nodiscard]] inline std::int64_t whole_steps(Real t0, Real t_end, Real h) {
  const StepPlan plan = plan_steps(t0, t_end, h);
  if (plan.miss == 0) return std::max<std::int64_t>(plan.steps, 0);
  return std::max<std::int64_t>(static_cast<std::int64_t>(std::floor((t_end - t0) / h)), 0);
}

struct IntegrationOutcome {
  std::int64_t steps = 0;  // steps taken
  bool diverged = false;   // stopped on a non-finite state or a failed step
  std::string failure;     // the failed step's message (empty for a non-finite state)
  Real time = 0;           // time reached (of the divergence, when diverged)
  bool stopped = false;    // the observer asked to stop
};

// Calls observer(k, t_k, state) after every step k = 1..steps (and once with
// k = 0 before the first); the observer returns false to stop early. The
// time is kept in double whatever the integrator's scalar S, and handed to
// each step rounded to S.
template <class S, class Observer>
IntegrationOutcome integrate(const BasicParticleSystem<S>& system, BasicIntegrator<S>& integrator, BasicState<S>& state,
                             Real t0, Real h, std::int64_t steps, Observer&& observer) {
  integrator.reset();
  IntegrationOutcome out;
  out.time = t0;
  if (!observer(std::int64_t{0}, t0, static_cast<const BasicState<S>&>(state))) {
    out.stopped = true;
    return out;
  }
  for (std::int64_t k = 0; k < steps; ++k) {
    const Real t = t0 + static_cast<Real>(k) * h;
    try {
      integrator.step(system, state, static_cast<S>(t), static_cast<S>(h));
    } catch (const StepFailure& e) {
      out.diverged = true;
      out.failure = e.what();
      out.time = t;
      return out;
    }
    out.steps = k + 1;
    out.time = t0 + static_cast<Real>(k + 1) * h;
    if (!state.all_finite()) {
      out.diverged = true;
      return out;
    }
    if (!observer(k + 1, out.time, static_cast<const BasicState<S>&>(state))) {
      out.stopped = true;
      return out;
    }
  }
  return out;
}

template <class S>
IntegrationOutcome integrate(const BasicParticleSystem<S>& system, BasicIntegrator<S>& integrator, BasicState<S>& state,
                             Real t0, Real h, std::int64_t steps) {
  return integrate(system, integrator, state, t0, h, steps,
                   [](std::int64_t, Real, const BasicState<S>&) { return true; });
}

}  // namespace odeval

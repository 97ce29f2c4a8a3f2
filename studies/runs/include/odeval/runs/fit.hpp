#pragma once
// Observed orders of convergence and power-law fits.

#include <odeval/core/real.hpp>

#include <limits>
#include <string>
#include <vector>

namespace odeval::runs {

// Slope of the least-squares line through (log x, log y).
[[nodiscard]] Real log_log_slope(const std::vector<Real>& x, const std::vector<Real>& y);

// One point of an error-vs-dt ladder.
struct LadderPoint {
  Real dt = 0;
  Real error = 0;
  bool valid = true;      // false for a diverged run
  bool rounding = false;  // the integrator's own rounding limits it (the caller's finding)
};

// The rule that picks the asymptotic range of an error-vs-dt ladder
// (coarse to fine). Each point left out is left out for one reason:
//   1. diverged: the run diverged or its error is not finite;
//   2. rounding (step 3 below) before the reference: a point the
//      integrator's rounding limits is its own, whatever the reference;
//      then reference: its error is below `reference_floor` (100 x the
//      reference's measured error: the reference cannot vouch for it);
//   3. rounding: the integrator's own rounding limits it, as the caller
//      found (the convergence study reruns the point in long double:
//      convergence.hpp);
//   4. pre-asymptotic: its error is above `ceiling` (a sizeable fraction of
//      the problem's scale), or, while at least three points remain, it is
//      the coarsest and the order between the two coarsest differs from the
//      order between the two finest by more than `order_tolerance`;
//   5. coarser than the `max_points` finest: the asymptotic range is the
//      small-dt end, where higher-order terms have died out (rk4 on an
//      eccentric orbit approaches 4 from above: 4.4, 4.25, 4.14 ...).
// The order is the least-squares slope over what remains (two points at least).
struct OrderFitRule {
  Real reference_floor = 0;
  Real ceiling = 0.05;
  Real order_tolerance = 0.5;
  std::size_t max_points = 4;
};

enum class LeftOut { kept, diverged, reference, rounding, pre_asymptotic, coarse };

struct OrderFit {
  bool ok = false;             // at least two points in the asymptotic range
  Real order = 0;              // fitted slope (NaN when !ok)
  std::vector<bool> used;      // per ladder point
  std::vector<LeftOut> why_k;  // per ladder point: why it was left out (kept when used)
  std::string why;             // which points were left out and why, as text
  [[nodiscard]] std::size_t count(LeftOut reason) const;
};

// The level of a run's accumulated rounding: n steps each rounding the
// coordinates (of `magnitude` scales) by about eps |x|, with random signs,
// walk to eps sqrt(n) |x| / L (eps: the run's scalar's epsilon, double's by
// default, float's 2^-23 for a float run: docs/precision.md). Measured
// floors of the built-in problems' fine ladders lie at 1 to 10 times it; an
// error below 100 times it may be limited by rounding (docs/studies.md).
[[nodiscard]] Real rounding_level(std::int64_t steps, Real magnitude,
                                  Real epsilon = std::numeric_limits<Real>::epsilon());

[[nodiscard]] OrderFit fit_order(const std::vector<LadderPoint>& ladder, const OrderFitRule& rule = {});

}  // namespace odeval::runs

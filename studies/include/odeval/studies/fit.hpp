#pragma once
// Observed orders of convergence and power-law fits.

#include <odeval/core/real.hpp>

#include <string>
#include <vector>

namespace odeval {

// Slope of the least-squares line through (log x, log y).
[[nodiscard]] Real log_log_slope(const std::vector<Real>& x, const std::vector<Real>& y);

// The rule that picks the asymptotic range of an error-vs-dt ladder.
//   1. Points that diverged or have a non-finite error are out.
//   2. Points at the roundoff floor (error < floor) are out.
//   3. Pre-asymptotic points (error > ceiling, a sizeable fraction of the
//      problem's scale) are out.
//   4. While at least three points remain, the coarsest is dropped when the
//      order between the two coarsest points differs from the order between
//      the two finest by more than `order_tolerance`.
//   5. Of what remains, the `max_points` finest are kept: the asymptotic
//      range is the small-dt end, where higher-order terms have died out
//      (rk4 on an eccentric orbit approaches 4 from above: 4.4, 4.25, 4.14 ...).
// The order is the least-squares slope over what remains (two points at least).
struct OrderFitRule {
  Real floor = 1e-11;
  Real ceiling = 0.05;
  Real order_tolerance = 0.5;
  std::size_t max_points = 4;
};

struct OrderFit {
  bool ok = false;         // at least two points in the asymptotic range
  Real order = 0;          // fitted slope (NaN when !ok)
  std::vector<bool> used;  // per ladder point
  std::string why;         // which points were left out and why
};

// dts from coarse to fine; errors[k] at dts[k]; valid[k] false for a diverged run.
[[nodiscard]] OrderFit fit_order(const std::vector<Real>& dts, const std::vector<Real>& errors,
                                 const std::vector<bool>& valid, const OrderFitRule& rule = {});

}  // namespace odeval

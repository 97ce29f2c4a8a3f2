#pragma once
// The error metrics (docs/metrics.md), defined once and used by every
// study, table and gate.

#include <odeval/problems/problem.hpp>

namespace odeval::references {

// max_i |x_i - x_ref,i| / L: an absolute error in scaled units (a
// component-wise relative error breaks where a coordinate crosses zero).
[[nodiscard]] Real position_error(const State& s, const State& ref, const Scales& scales);
// max_i |v_i - v_ref,i| / V.
[[nodiscard]] Real velocity_error(const State& s, const State& ref, const Scales& scales);

// |P(t) - P(0)| / P_s and |L(t) - L(0)| / L_s.
[[nodiscard]] Real momentum_drift(const Problem& p, const State& s);
[[nodiscard]] Real angular_momentum_drift(const Problem& p, const State& s);

// The largest excursion of the state from its initial value, in scales:
// max(max_i |x_i - x_i(0)| / L, max_i |v_i| / V). Stability and divergence
// are judged on it. Cheap (one pass, one square root per coordinate set),
// so the studies check it after every step.
[[nodiscard]] Real excursion(const Problem& p, const State& s);

// The size of the problem's coordinates in its scales, at least 1:
// max(1, max |x_i(0)| / L, max |v_i(0)| / V), componentwise. Rounding errors
// are relative to the coordinates, not to the scales (a spring whose rest
// length is 10 and whose amplitude is 0.5 rounds at 10 eps, not eps).
[[nodiscard]] Real coordinate_magnitude(const Problem& p);

// An excursion beyond this many scales is a blow-up: the run is stopped and
// reported as diverged at that step's time. A linear instability passes it
// within a few steps of leaving the problem's scale; a bounded motion of the
// problem never reaches it.
inline constexpr Real kBlowUpExcursion = 1e3;

}  // namespace odeval::references

#pragma once
// The stability study (DESIGN.md section 5): the largest stable dt of each
// integrator on each problem, found by bisection between a stable and an
// unstable dt, beside the theoretical limit where one is known.
//
// Stable at dt: over the span, the state stays finite and within `factor` of
// its initial scale (max_i |x_i - x_i(0)| / L and max_i |v_i| / V at most
// `factor`). Bisection assumes one stable interval (0, dt*]; it starts from
// the theoretical limit +-2% where one is known (the runs confirm the
// bracket or widen it), else from T / 10. "none" means no
// dt down to `dt_floor` periods (or 0.25 / w_max, when that is smaller: a
// stiff problem's explicit limits lie far below its time scale) was stable.
//
// The theoretical limit of an explicit method is (h w)_max / w_max. On a
// stiff problem (Stiffness::stiff) w_max is computed, sqrt(lambda_max(M^-1 K))
// at the initial state (stiffness_spectrum.hpp), damped or not (the undamped
// limit, which light damping barely moves); otherwise it is the problem's
// stated max_frequency, on undamped problems only. Implicit methods (names
// starting "implicit-") have no limit: A-stable. On stiff problems every
// method is also run once at the frame time 1/60 s, the step an animation
// would like to take. A-stability is a property of the linearised problem:
// on a strongly nonlinear stiff problem an implicit method's measured limit
// is where its Newton iteration stops converging (backward Euler) or where
// the nonlinear instability of the midpoint rule sets in (Simo, Tarnow and
// Wong 1992), and the bisection finds it.

#include <odeval/studies/study_inputs.hpp>
#include <odeval/studies/table.hpp>

#include <optional>
#include <stop_token>
#include <vector>

namespace odeval {

struct StabilitySettings {
  std::optional<Real> periods;  // span in the problem's time scale; default: the problem's drift span
  Real factor = 10;
  Real dt_floor = 1e-4;  // smallest dt tried, in periods (time scales)
  Real relative_tolerance = 1e-3;
  // false: implicit methods on stiff problems get only the run at the frame
  // time, not the bisection (whose runs at large dt are Newton iterations
  // with a sparse factorisation each: half a minute for backward Euler on
  // cloth-stiff). The default study's choice; `odeval stability` bisects.
  bool bisect_implicit_on_stiff = true;
};

// The limit of h w on the undamped oscillator (DESIGN.md section 3), or
// nothing for a scheme with no stable h (explicit Euler) or an unknown one.
[[nodiscard]] std::optional<Real> oscillator_stability_limit(const std::string& integrator);

// The frame time of an animation at 60 frames per second.
inline constexpr Real kFrameTime = Real{1} / 60;

struct StabilityCase {
  std::int64_t case_index = 0;  // problem * integrators + integrator, in the unsharded run
  std::string problem;
  std::string integrator;
  Real span = 0;
  std::optional<Real> largest_stable_dt;  // empty: none (or not bisected)
  bool bisected = true;
  std::optional<Real> theoretical_dt;  // limit / w_max: see above
  std::string theory_note;
  int runs = 0;
  std::optional<bool> stable_at_frame_time;  // stiff problems only (span >= 1/60 s)
};

struct StabilityResult {
  std::vector<StabilityCase> cases;
  [[nodiscard]] Table table() const;
};

// A triggered `stop` ends the run with Interrupted.
[[nodiscard]] bool stable_at(const Problem& p, const IntegratorChoice& integrator, Real dt, Real span, Real factor,
                             const std::stop_token& stop = {});

[[nodiscard]] StabilityResult run_stability(const std::vector<Problem>& problems,
                                            const std::vector<IntegratorChoice>& integrators,
                                            const StabilitySettings& settings, const RunControl& control);

}  // namespace odeval

#pragma once
// The stability study: the largest dt of each integrator on each problem
// below which every dt is stable, beside the theoretical limit where one is
// known and the linear limit of spring problems (docs/stability.md).
//
// Stable at dt: over the span, the state stays finite and within `factor` of
// its initial scale (max_i |x_i - x_i(0)| / L and max_i |v_i| / V at most
// `factor`).
//
// 1. Bisection between a stable and an unstable dt, from the theoretical
//    limit +-2% where one is known (the runs confirm the bracket or widen
//    it), else from T / 10 doubled or halved. The stable dt need not form
//    one interval (forest-ruth on a damped oscillator has an island above a
//    gap), so the bisection's result is only the top of the stretch it
//    landed in.
// 2. Every dt below it is checked on a geometric grid of ratio 1.01, so
//    that no unstable gap wider than 1% of dt is missed: on spring problems
//    up to 20 free particles by the growth over the span, rho^steps, of
//    the one-step map of the linearisation (linear_step_map.hpp), down to
//    the floor; otherwise on [h/2, h] and at h/4: on larger spring problems
//    by the map's growth estimated by power iteration, elsewhere by runs
//    (gaps below h/2 narrower than a factor 2, or below h/4, can be missed:
//    the resolution column says which). A run confirms each instability
//    the map shows. The lowest unstable dt found ends
//    the contiguous stretch; its edge is bisected by runs. Stable stretches
//    above it are islands, in a column of their own.
// "none" means no dt down to `dt_floor` periods (or 0.25 / w_max, when that
// is smaller: a stiff problem's explicit limits lie far below its time
// scale) was stable, or the linear map is unstable at every dt down to the
// floor (explicit Euler without damping: its finite-span figure, which
// shrinks as the span grows, is then a note).
//
// The theoretical limit of an explicit method is (h w)_max / w_max. On a
// stiff problem (Stiffness::stiff) w_max is computed, sqrt(lambda_max(M^-1 K))
// at the initial state (stiffness_spectrum.hpp), damped or not (the undamped
// limit, which light damping barely moves); otherwise it is the problem's
// stated max_frequency, on undamped problems only. Where no such formula
// applies and the one-step map exists, the theoretical limit is the linear
// limit: the smallest h where the map's spectral radius exceeds 1. Implicit
// methods (names starting "implicit-") have no limit: A-stable. On stiff
// problems every method is also run once at the frame time 1/60 s, the step
// an animation would like to take. A-stability is a property of the
// linearised problem: on a strongly nonlinear stiff problem an implicit
// method's measured limit is where its Newton iteration stops converging
// (backward Euler) or where the nonlinear instability of the midpoint rule
// sets in (Simo, Tarnow and Wong 1992), and the bisection finds it.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>
#include <odeval/runs/precision.hpp>

#include <optional>
#include <stop_token>
#include <vector>

namespace odeval::runs {

struct StabilitySettings {
  std::optional<Real> periods;  // span in the problem's time scale; default: the problem's drift span
  Real factor = 10;
  Real dt_floor = 1e-4;  // smallest dt tried, in periods (time scales)
  Real relative_tolerance = 1e-3;
  // The grid below the bisected dt h on which every dt is checked, and
  // (where runs check it) the halvings below h / 2: down to h / 2^halvings.
  Real grid_ratio = 1.01;
  int halvings = 2;
  // false: implicit methods on stiff problems get only the run at the frame
  // time, not the bisection (whose runs at large dt are Newton iterations
  // with a sparse factorisation each: half a minute for backward Euler on
  // cloth-stiff). The default study's choice; `odeval stability` bisects.
  bool bisect_implicit_on_stiff = true;
  // false: every dt below the bisection's is checked by runs, also where
  // the one-step map of the linearisation exists.
  bool use_linear_map = true;
  // The scalars the runs step in, each its own case (docs/stability.md): a
  // float run rounds the system and initial state to float once and is
  // judged, converted back to double, by the same bound. The theory (the
  // formulas and the one-step map) is the method's, the same in any
  // precision.
  std::vector<Precision> precisions = {Precision::double_precision};
  FloatSubset float_subset{};  // in float only the cases it includes
};

// The limit of h w on the undamped oscillator (docs/stability.md), or
// nothing for a scheme with no stable h (explicit Euler) or an unknown one.
[[nodiscard]] std::optional<Real> oscillator_stability_limit(const std::string& integrator);

// The frame time of an animation at 60 frames per second.
inline constexpr Real kFrameTime = Real{1} / 60;

struct StabilityCase {
  // (precision * problems + problem) * integrators + integrator, in the
  // unsharded run (a float case outside float_subset leaves its index
  // unused).
  std::int64_t case_index = 0;
  std::string problem;
  std::string integrator;
  Precision precision = Precision::double_precision;
  Real span = 0;
  // Every dt in (0, largest_stable_dt] stable (to the resolution); empty:
  // none (or not bisected).
  std::optional<Real> largest_stable_dt;
  bool bisected = true;
  std::optional<Real> bisected_dt;  // where the bisection ended: the top of an island, or the limit
  struct Island {
    Real low = 0, high = 0;  // stable on the grid from low to high (high bisected when it is the top)
  };
  std::vector<Island> islands;  // above largest_stable_dt, ascending
  std::string resolution;       // how the dt below the limit were checked
  // When largest_stable_dt is none because the linear map is unstable at
  // every h (or the theory says so): the finite span's contiguous figure.
  std::optional<Real> finite_span_dt;
  std::optional<Real> theoretical_dt;  // limit / w_max, else the linear limit: see above
  std::string theory_note;
  // The linear limit from the one-step map of the linearisation at t0
  // (spring problems); linear_unstable: the map is unstable down to the floor.
  std::optional<Real> linear_dt;
  bool linear_unstable = false;
  int runs = 0;
  std::optional<bool> stable_at_frame_time;  // stiff problems only (span >= 1/60 s)
  // The bracket's doubling reached the span with every dt stable: no
  // instability was found, and the bisected figure is the search's end.
  bool search_end_stable = false;
};

// The case's verdict as a code (the stability table's verdict_code): as_theory
// when largest_stable_dt / theoretical_dt is within `tolerance` of 1,
// below_theory, above_theory, no_theory (a limit, no formula), unstable
// ("none"), not_bisected, no_limit_found (stable up to the search's end).
[[nodiscard]] const char* stability_verdict(const StabilityCase& c, Real tolerance);

// What the study resolves of a limit, relative: the bisection's tolerance
// plus the grid's step (an instability between two grid points is unseen).
[[nodiscard]] Real theory_tolerance(const StabilitySettings& s);

struct StabilityResult {
  std::vector<StabilityCase> cases;
  Real tolerance = theory_tolerance(StabilitySettings{});  // theory_tolerance of the settings run
  [[nodiscard]] output::Table table() const;
};

// The linear limit of `integrator` on `p`: the smallest h in [floor,
// ceiling] where the spectral radius of the one-step map of the
// linearisation at t0 exceeds 1 + kSpectralTolerance, found on a grid of
// ratio 1.01 up from `floor` and bisected to 1e-6. Empty when there is no
// map (linear_step_map.hpp). `unstable_everywhere`: already at the floor;
// `dt` empty and not unstable_everywhere: stable up to the ceiling.
struct LinearLimit {
  std::optional<Real> dt;
  bool unstable_everywhere = false;
};
inline constexpr Real kSpectralTolerance = 1e-9;
[[nodiscard]] std::optional<LinearLimit> linear_stability_limit(const Problem& p,
                                                                const execution::IntegratorChoice& integrator,
                                                                Real floor, Real ceiling);

// A triggered `stop` ends the run with Interrupted. In float the run steps
// in float (the integrator's float form; std::invalid_argument when it has
// none) and its states are judged in double.
[[nodiscard]] bool stable_at(const Problem& p, const execution::IntegratorChoice& integrator, Real dt, Real span,
                             Real factor, const std::stop_token& stop = {},
                             Precision precision = Precision::double_precision);

// Throws std::invalid_argument, before any run, when settings.precisions
// includes float and an integrator or a problem's forces have no float form
// (require_precisions).
[[nodiscard]] StabilityResult run_stability(const std::vector<Problem>& problems,
                                            const std::vector<execution::IntegratorChoice>& integrators,
                                            const StabilitySettings& settings, const execution::RunControl& control);

}  // namespace odeval::runs

#pragma once
// The dt advisor: for an error target on a problem, the largest dt each
// integrator can take and what that costs, from a convergence (position,
// velocity) or drift (energy) ladder run for the purpose.
//
// For each integrator: a ladder dt = G / n, n = n0 * 2^k, goes from the
// problem's own dt coarser or finer until it brackets the target (and one
// level past it, for the fit). The errors are fitted by C h^p over their
// asymptotic range (fit_order's rule); the fit is solved for the h where it
// meets the target, rounded down onto the grid G / n and capped at the
// stability study's limit over the span: the largest dt below which every dt
// is stable (an island of stability above an unstable gap is never used:
// every run the advisor makes is at or below the cap). Then the
// recommendation is verified by a run at that dt. Where the run misses the
// target (the fit did not hold), or where there is no fit, the answer is
// bisected (over n) between the largest dt seen to meet the target and the
// smallest seen to miss it, and the table says so.
//
// In float (precisions) the runs are the convergence study's float runs
// (docs/precision.md): the problem rounded to float, stepped in float and
// measured in double against the same double reference; the stability cap
// is double's. Float's rounding sets a floor under the error: below an
// optimum dt the error rises again. Where the finer ladder measures two
// successive errors both larger than the smallest so far before the target
// is met, the search stops there and the answer is that the target is not
// reachable in float, with the smallest error measured and its dt.
//
// G is the problem's output interval for position and velocity targets (the
// errors are the maximum over the output times, as in the convergence
// study, so every dt must land on them) and the span for an energy target
// (the maximum sampled relative energy error, or energy budget, of the drift
// study, so that the last step ends the span).

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/precision.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace odeval::runs {

struct AdviceTarget {
  enum class Kind {
    position,           // max_i |x_i - x_ref,i| / L
    position_metres,    // max_i |x_i - x_ref,i|
    velocity,           // max_i |v_i - v_ref,i| / V
    velocity_metres_s,  // max_i |v_i - v_ref,i|
    energy,             // max |E + W - E0| / E_s over the span
  };
  Kind kind = Kind::position;
  Real value = 0;
  [[nodiscard]] bool is_energy() const { return kind == Kind::energy; }
  [[nodiscard]] bool is_velocity() const { return kind == Kind::velocity || kind == Kind::velocity_metres_s; }
  // The target in the study's scaled units on `p` (an absolute target
  // divided by L or V).
  [[nodiscard]] Real scaled(const Problem& p) const;
  // "position <= 0.001 L", "position <= 0.01 m", "energy <= 1e-06 E_s".
  [[nodiscard]] std::string text() const;
};

// Parses KIND=VALUE: position, position-m, velocity, velocity-mps, energy,
// VALUE finite and > 0. Throws std::invalid_argument naming --target and the
// accepted forms.
[[nodiscard]] AdviceTarget parse_advice_target(const std::string& text);

struct AdviceSettings {
  AdviceTarget target;
  std::optional<Real> t_end;     // span end; default: the problem's convergence (or drift) span
  std::int64_t max_steps = 1e7;  // the finest dt tried: at most this many steps over the span
  int max_bisections = 12;       // runs spent bisecting when the fit does not hold
  // Each its own case; float for position and velocity targets only (the
  // drift runs of an energy target have no float form).
  std::vector<Precision> precisions{Precision::double_precision};
};

struct AdvicePoint {
  Real dt = 0;
  std::int64_t steps = 0;
  std::uint64_t force_evaluations = 0;
  // An implicit method's linear algebra (position and velocity targets; the
  // drift runs of an energy target report force evaluations only).
  std::optional<LinearAlgebraWork> linear_algebra;
  Real error = 0;  // NaN when diverged
  bool diverged = false;
  std::string failure;  // "diverged at t = ..." or a failed step's message
  std::string role;     // "ladder", "verify", "bisect"
  bool in_fit = false;
  bool rounding = false;  // its scalar's rounding limits the error (run_convergence_point; energy: advice.cpp)
  Real wall_seconds = 0;
  [[nodiscard]] bool meets(Real target) const { return !diverged && error <= target; }
};

struct AdviceCase {
  std::int64_t case_index = 0;
  std::string problem;
  std::string integrator;
  Precision precision = Precision::double_precision;
  Real span = 0;
  Real target = 0;  // scaled
  // The reference's measured error in the target's metric (NaN for an
  // energy target, which needs no reference, or when unmeasured).
  Real reference_error = std::numeric_limits<Real>::quiet_NaN();
  Real grid = 0;                    // G: every dt tried is G / n
  std::vector<AdvicePoint> points;  // in the order they were run
  bool fit_ok = false;
  Real order = 0;
  Real constant = 0;  // C in C h^p (scaled units)
  std::string fit_why;
  std::optional<Real> fit_dt;              // where the fit meets the target, before rounding and capping
  std::optional<Real> stable_dt;           // every dt up to it stable over the span; empty: none
  std::optional<std::size_t> recommended;  // index into points
  std::string status;                      // a sentence
  std::string status_code;                 // its first part as a code, one-to-one (table's notes)
  [[nodiscard]] const AdvicePoint* recommendation() const { return recommended ? &points[*recommended] : nullptr; }
  // The run with the smallest error that did not diverge (none: every run
  // diverged, or none was made).
  [[nodiscard]] const AdvicePoint* best() const;
};

struct AdviceResult {
  AdviceTarget target;
  std::vector<AdviceCase> cases;
  std::vector<std::string> reference_failures;           // per problem that could not be measured
  std::vector<references::ProblemReference> references;  // per problem (none for an energy target)
  [[nodiscard]] output::Table table() const;             // one row per case: the advice
  [[nodiscard]] output::Table points_table() const;      // every run, for the error-against-cost figure
  [[nodiscard]] bool complete() const { return reference_failures.empty(); }
};

// Throws std::invalid_argument on a bad span, a target the reference cannot
// resolve, or a precision an integrator or the target has no float form for.
[[nodiscard]] AdviceResult run_advice(const std::vector<Problem>& problems,
                                      const std::vector<execution::IntegratorChoice>& integrators,
                                      const AdviceSettings& settings, const execution::RunControl& control);

}  // namespace odeval::runs

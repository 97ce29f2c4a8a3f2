#pragma once
// The convergence study (docs/studies.md): for each problem and integrator,
// a dt ladder, the global error (docs/metrics.md) against a reference whose
// own error is measured (the maximum over output times common to the whole
// ladder), the observed order between successive dt and the order fitted
// over the asymptotic range (fit.hpp).

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/fit.hpp>
#include <odeval/runs/precision.hpp>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace odeval::runs {

struct ConvergenceSettings {
  std::string reference;         // empty: per problem (default_reference)
  Real reference_tolerance = 0;  // rtol = atol of a numerical reference (scaled by L, V); 0: its default
  std::vector<Real> dts;         // explicit ladder (coarse to fine); empty: from below or the problem
  std::optional<Real> dt_max;    // with levels: dt_max / 2^k
  std::optional<int> levels;
  std::optional<Real> t_end;  // span; default: the problem's
  OrderFitRule fit;
  long reference_max_steps = 0;  // cap on the reference solver's steps per output (0: default)
  // Each problem and integrator is run in each, in this order, as its own
  // case (in float only those float_subset includes); float needs the
  // integrator's make_float.
  std::vector<Precision> precisions{Precision::double_precision};
  FloatSubset float_subset{};
  // A float case's halving ladder (not an explicit --dt list) goes on past
  // its finest dt, halving, until the error turns upward, at most this many
  // more dt.
  int float_levels_beyond = 6;
};

struct ConvergencePoint {
  Real dt = 0;
  std::int64_t steps = 0;
  std::uint64_t force_evaluations = 0;
  LinearAlgebraWork linear_algebra;  // an implicit method's, in the double run (integrator.hpp)
  Real error_position = 0;
  Real error_velocity = 0;
  // The same run in long double (NaN when not run: only a point whose error
  // is within 100 times its rounding level is rerun, and only an integrator
  // that exists in long double). Where it differs from the double run's by
  // more than a tenth, double's rounding limits the point (a tenth of the
  // finest error moves a 4-point fit's order by about 0.04).
  Real error_position_long_double = std::numeric_limits<Real>::quiet_NaN();
  Real error_velocity_long_double = std::numeric_limits<Real>::quiet_NaN();
  // A float point's counterpart: the same run in double (NaN when not run:
  // only a float point whose error is within 100 times float's rounding
  // level is rerun). Where it differs from the float run's by more than a
  // tenth, float's rounding limits the point.
  Real error_position_double = std::numeric_limits<Real>::quiet_NaN();
  Real error_velocity_double = std::numeric_limits<Real>::quiet_NaN();
  bool rounding_position = false;  // the point is left out of the position fit for rounding
  bool rounding_velocity = false;
  bool diverged = false;
  Real diverged_at = 0;
  std::string failure;  // a failed step's message (an implicit method's Newton iteration)
  Real wall_seconds = 0;
};

struct ConvergenceCase {
  // (precision * problems + problem) * integrators + integrator, in the
  // unsharded run (a float case outside float_subset leaves its index
  // unused).
  std::int64_t case_index = 0;
  std::string problem;
  std::string integrator;
  Precision precision = Precision::double_precision;
  int expected_order = 0;  // the theory of the scheme as implemented on this problem
  std::vector<ConvergencePoint> points;
  OrderFit fit_position;
  OrderFit fit_velocity;
  // The problem's reference, shared with every case of the problem and with
  // ConvergenceResult::references: its name, settings, failure and measured
  // error are read there.
  std::shared_ptr<const references::ProblemReference> reference;
  // The reference's failure (non-empty: the case could not be measured), as
  // the gates read it.
  std::string reference_failure;
};

struct ConvergenceResult {
  std::vector<ConvergenceCase> cases;
  // One per problem, in problem order, shared with the cases.
  std::vector<std::shared_ptr<const references::ProblemReference>> references;
  std::int64_t total_cases = 0;  // in the unsharded run
  // Problems x integrators: the double cases' indices are below it, a float
  // case's from it (in the unsharded run).
  std::int64_t cases_per_precision = 0;
  [[nodiscard]] output::Table points_table() const;
  [[nodiscard]] output::Table fits_table() const;
  [[nodiscard]] bool complete() const;  // no reference failed
};

// The ladder a study uses for `p`; throws std::invalid_argument on dt <= 0 or
// non-finite, dt above the span, levels < 2, or a dt that does not divide the
// output interval.
[[nodiscard]] std::vector<Real> convergence_ladder(const Problem& p, const ConvergenceSettings& s);

// One point of a ladder: `choice` at `dt` (which divides p's output
// interval) over ref's times, its error the maximum over them. A blow-up or a
// non-finite state is reported as diverged at the step it happens.
// `coarser`: the point at the next coarser dt of the same ladder, if any (a
// point finer than one that rounding limits is taken as limited too, not
// rerun in long double, or in double for a float point). In float, throws
// std::invalid_argument when `choice` has no float form or p's forces no
// float evaluation.
[[nodiscard]] ConvergencePoint run_convergence_point(const Problem& p, const execution::IntegratorChoice& choice,
                                                     Real dt, const references::ProblemReference& ref,
                                                     const std::stop_token& stop = {},
                                                     const ConvergencePoint* coarser = nullptr,
                                                     Precision precision = Precision::double_precision);

// Throws std::invalid_argument before running anything on a bad ladder
// (convergence_ladder), on float asked of an integrator without a float form
// (naming it) or on a problem whose forces have no float evaluation.
[[nodiscard]] ConvergenceResult run_convergence(const std::vector<Problem>& problems,
                                                const std::vector<execution::IntegratorChoice>& integrators,
                                                const ConvergenceSettings& settings,
                                                const execution::RunControl& control);

}  // namespace odeval::runs

#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/crosscheck.hpp>

#include <odeval/core/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace odeval::runs {

using execution::parallel_for_after;
using execution::Progress;
using execution::RunControl;
using output::Cell;
using output::Table;
using references::default_reference;
using references::output_times;
using references::ProblemReference;
using references::reference_difference;
using references::ReferenceRequest;
using references::solve_reference;

namespace {

constexpr const char* kExtended = "rkf78-long-double";

template <class F>
bool has_force(const Problem& p) {
  return std::any_of(p.system.forces().begin(), p.system.forces().end(),
                     [](const auto& f) { return dynamic_cast<const F*>(f.get()) != nullptr; });
}

std::string truth_of(const Problem& p) { return p.exact ? "closed-form" : kExtended; }

// The times a problem is checked at: 197 over the span, not commensurate
// with its period.
std::vector<Real> check_times(const Problem& p, const CrosscheckSettings& s) {
  const Real span = crosscheck_span(p, s);
  return output_times(p.t0, p.t0 + span, span / 197);
}

}  // namespace

Real crosscheck_span(const Problem& p, const CrosscheckSettings& s) {
  if (s.periods) return *s.periods * p.scales.time;
  return p.stiffness == Stiffness::stiff ? p.run.t_end : 10 * p.scales.time;
}

std::string skip_reason(const Problem& p, const std::string& reference) {
  const bool stiff = p.stiffness == Stiffness::stiff;
  if (reference == "cvode-adams" && stiff) {
    return "CVODE Adams' fixed-point iteration follows a stiff problem's fastest modes: not a reference for it";
  }
  if (reference == "gsl-rkf45" && stiff) {
    return "an explicit 4(5) pair at 1e-12 on a stiff problem takes steps at its stability limit: not a reference "
           "for it";
  }
  if (reference == "gsl-msbdf" && p.system.size() > 100) {
    return "its dense Jacobian of " + std::to_string(6 * p.system.size()) + " rows: cvode-bdf is the BDF for it";
  }
  return {};
}

// The accuracy bars, by problem class and reference: ten times the largest
// scaled position or velocity error measured on the built-in problems of the
// class at the reference's default tolerance (docs/references.md gives the
// measurements), rounded up to 1, 2, 3 or 5 times a power of ten. A bar
// catches a change that costs a solver a decade of accuracy.
struct Bar {
  const char* reference;
  Real orbits;         // gravitation: two-body orbits, the figure-eight, the outer planets
  Real springs;        // non-stiff spring problems
  Real stiff_springs;  // the rope, the cloths, the stiff chain
  Real other;          // free fall, the projectile with drag
};
constexpr Bar kBars[] = {
    {"cvode-adams", 3e-8, 5e-11, 1e-6, 2e-12}, {"cvode-bdf", 1e-6, 5e-9, 3e-8, 1e-11},
    {"gsl-rk8pd", 1e-9, 5e-12, 3e-10, 1e-12},  {"gsl-rkf45", 1e-6, 2e-9, 1e-6, 2e-11},
    {"gsl-msbdf", 5e-5, 2e-7, 3e-7, 3e-9},     {"rkf78-long-double", 1e-12, 5e-14, 1e-12, 2e-13},
};

Real crosscheck_bound(const Problem& p, const std::string& reference) {
  for (const Bar& b : kBars) {
    if (reference != b.reference) continue;
    if (has_force<Gravitation>(p)) return b.orbits;
    if (has_force<SpringNetwork>(p) || has_force<GridSprings>(p)) {
      return p.stiffness == Stiffness::stiff ? b.stiff_springs : b.springs;
    }
    return b.other;
  }
  return 1e-6;  // a reference with no bar of its own
}

bool CrosscheckCase::passes() const {
  return skipped.empty() && failure.empty() && error.position <= bound && error.velocity <= bound;
}

CrosscheckResult run_crosscheck(const std::vector<Problem>& problems, const CrosscheckSettings& settings,
                                const RunControl& control) {
  for (const auto& name : settings.references) (void)reference_entry(name);  // unknown names throw
  CrosscheckResult result;
  struct Job {
    std::size_t problem;
    std::string reference;
    std::string skipped;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& p = problems[i];
    const Real span = crosscheck_span(p, settings);
    if (!std::isfinite(span) || span <= 0) throw std::invalid_argument("--periods: expected a span > 0");
    const std::string truth = truth_of(p);
    for (const ReferenceEntry& e : reference_catalog()) {
      const std::string name(e.name);
      if (name == truth) continue;
      const bool named =
          std::find(settings.references.begin(), settings.references.end(), name) != settings.references.end();
      if (!settings.references.empty() && !named && name != default_reference(p)) continue;
      std::string why = settings.all_pairings || named || name == default_reference(p) ? "" : skip_reason(p, name);
      jobs.push_back({i, name, std::move(why)});
    }
  }
  result.truths.resize(problems.size());
  result.cases.resize(jobs.size());
  Progress progress("crosscheck", jobs.size(), control.progress);
  const auto solve_truth = [&](std::size_t i) {
    const Problem& p = problems[i];
    result.truths[i] = solve_reference(control, p, check_times(p, settings),
                                       ReferenceRequest{.name = truth_of(p), .measure_error = true});
  };
  parallel_for_after(
      problems.size(), jobs.size(), control.jobs, control.stop, solve_truth,
      [&](std::size_t n) { return jobs[n].problem; },
      [&](std::size_t n) {
        const Job& job = jobs[n];
        const Problem& p = problems[job.problem];
        const ProblemReference& truth = result.truths[job.problem];
        CrosscheckCase& c = result.cases[n];
        c.problem = p.name;
        c.reference = job.reference;
        c.against = truth.name;
        c.skipped = job.skipped;
        c.truth_error = truth.error;
        c.bound = crosscheck_bound(p, job.reference);
        if (c.skipped.empty()) {
          const ProblemReference r = solve_reference(control, p, truth.times, ReferenceRequest{.name = job.reference});
          c.statistics = r.statistics;
          c.seconds = r.solve_seconds;
          if (!truth.ok()) {
            c.failure = truth.failure;
          } else if (!r.ok()) {
            c.failure = r.failure;
          } else {
            c.error = reference_difference(r, truth, p.scales);
          }
        }
        progress.advance();
      });
  return result;
}

bool CrosscheckResult::all_pass() const {
  return std::all_of(cases.begin(), cases.end(),
                     [](const CrosscheckCase& c) { return !c.skipped.empty() || c.passes(); });
}

Table CrosscheckResult::table() const {
  Table t;
  t.name = "crosscheck";
  t.title = "Reference cross-check";
  t.columns = {"problem", "reference", "against",         "error_position", "error_velocity", "against_error",
               "bound",   "steps",     "rhs_evaluations", "solve_seconds",  "verdict"};
  for (const auto& c : cases) {
    const Cell truth_error = c.truth_error.measured() ? Cell{c.truth_error.position} : Cell{};
    std::string verdict = !c.skipped.empty()   ? "skipped: " + c.skipped
                          : !c.failure.empty() ? "FAILED: " + c.failure
                          : c.passes()         ? "PASS"
                                               : "FAIL";
    if (!c.skipped.empty() || !c.failure.empty()) {
      t.rows.push_back({c.problem, c.reference, c.against, {}, {}, truth_error, c.bound, {}, {}, {}, verdict});
      continue;
    }
    t.rows.push_back({c.problem, c.reference, c.against, c.error.position, c.error.velocity, truth_error, c.bound,
                      static_cast<std::int64_t>(c.statistics.steps),
                      static_cast<std::int64_t>(c.statistics.rhs_evaluations), c.seconds, verdict});
  }
  t.notes.push_back(
      "Errors: the maximum over 197 output times of the scaled position (velocity) error against the closed form, "
      "or against rkf78-long-double where there is none (docs/metrics.md); against_error: that truth's own error, "
      "measured (docs/references.md).");
  t.notes.push_back(
      "Span: 10 time scales, or a stiff problem's convergence span. bound: the accuracy each reference reaches at "
      "its default tolerance on the built-in problems, measured, with a margin (docs/references.md).");
  return t;
}

}  // namespace odeval::runs

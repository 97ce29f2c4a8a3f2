#include <odeval/core/number_text.hpp>

#include <odeval/core/scalar_cast.hpp>
#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/convergence.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace odeval::runs {

using execution::integrate_interruptibly;
using execution::IntegratorChoice;
using execution::parallel_for_after;
using execution::Progress;
using execution::RunControl;
using output::add_row;
using output::Cell;
using output::Table;
using references::coordinate_magnitude;
using references::excursion;
using references::kBlowUpExcursion;
using references::output_times;
using references::position_error;
using references::ProblemReference;
using references::ReferenceError;
using references::ReferenceRequest;
using references::solve_reference;
using references::velocity_error;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

Real span_end(const Problem& p, const ConvergenceSettings& s) { return s.t_end ? *s.t_end : p.run.t_end; }

// The case's ladder as the fit sees it: a point is left out for the
// reference below 100 times the reference's measured error (position or
// velocity, as fitted).
OrderFit fit_of(const ConvergenceCase& c, bool velocity, OrderFitRule rule) {
  std::vector<LadderPoint> ladder;
  for (const auto& pt : c.points) {
    ladder.push_back({pt.dt, velocity ? pt.error_velocity : pt.error_position, !pt.diverged,
                      velocity ? pt.rounding_velocity : pt.rounding_position});
  }
  const Real e = velocity ? c.reference->error.velocity : c.reference->error.position;
  if (std::isfinite(e)) rule.reference_floor = std::max(rule.reference_floor, 100 * e);
  return fit_order(ladder, rule);
}

}  // namespace

namespace {

struct RunErrors {
  std::int64_t steps = 0;
  std::uint64_t force_evaluations = 0;
  LinearAlgebraWork linear_algebra;
  Real position = 0;
  Real velocity = 0;
  bool diverged = false;
  Real diverged_at = 0;
  std::string failure;
};

// One run of `integrator` in scalar S at dt, its errors against ref's
// states (the maximum over ref's times, taken in double). A blow-up or a
// non-finite state is reported as diverged at the step it happens.
template <class S>
RunErrors run_against(const Problem& p, const BasicParticleSystem<S>& system, BasicIntegrator<S>& integrator, Real dt,
                      const ProblemReference& ref, const std::stop_token& stop) {
  RunErrors r;
  const std::int64_t every = dividing_steps(p.run.output_interval, dt);
  const std::int64_t steps = every * static_cast<std::int64_t>(ref.times.size());
  BasicState<S> s = scalar_cast<S>(p.initial);
  bool blown = false;
  State here(p.initial.size());
  const IntegrationOutcome out = integrate_interruptibly(
      stop, system, integrator, s, p.t0, dt, steps, [&](std::int64_t k, Real, const BasicState<S>& st) {
        if constexpr (std::is_same_v<S, Real>) {
          // Every step, not only at output times: a blow-up is reported at
          // the step it happens.
          if (excursion(p, st) > kBlowUpExcursion) {
            blown = true;
            return false;
          }
          if (k == 0 || k % every != 0) return true;
          const State& at = st;
          const State& truth = ref.states[static_cast<std::size_t>(k / every - 1)];
          r.position = std::max(r.position, position_error(at, truth, p.scales));
          r.velocity = std::max(r.velocity, velocity_error(at, truth, p.scales));
        } else {
          if (k == 0 || k % every != 0) return true;
          here.data() = st.data().template cast<Real>();
          if (excursion(p, here) > kBlowUpExcursion) {
            blown = true;
            return false;
          }
          const State& truth = ref.states[static_cast<std::size_t>(k / every - 1)];
          r.position = std::max(r.position, position_error(here, truth, p.scales));
          r.velocity = std::max(r.velocity, velocity_error(here, truth, p.scales));
        }
        return true;
      });
  r.steps = out.steps;
  r.force_evaluations = integrator.force_evaluations();
  r.linear_algebra = integrator.linear_algebra();
  if (out.diverged || blown) {
    r.diverged = true;
    r.diverged_at = out.time;
    r.failure = out.failure;
    r.position = kNaN;
    r.velocity = kNaN;
  }
  return r;
}

// Whether a run's rounding limits its error `e`, given the same run's error
// in a wider scalar (long double for a double run, double for a float run;
// NaN: not rerun) and its rounding level.
bool rounding_limits(Real e, Real e_wider, Real level) {
  if (!(e < 100 * level)) return false;
  if (std::isnan(e_wider)) return true;  // no wider run: the level decides
  return std::abs(e - e_wider) > e / 10;
}

}  // namespace

namespace {

// What a run of the point measured: its steps, work, outcome and errors.
void record_run(ConvergencePoint& pt, const RunErrors& r) {
  pt.steps = r.steps;
  pt.force_evaluations = r.force_evaluations;
  pt.linear_algebra = r.linear_algebra;
  pt.diverged = r.diverged;
  pt.diverged_at = r.diverged_at;
  pt.failure = r.failure;
  pt.error_position = r.position;
  pt.error_velocity = r.velocity;
}

// The float run of a point and its rounding: the level is float's (its
// epsilon 2^-23, docs/precision.md), and where the error is within 100 times
// it the same run in double takes the long double rerun's place.
void run_float_point(ConvergencePoint& pt, const Problem& p, const IntegratorChoice& choice, Real dt,
                     const ProblemReference& ref, const std::stop_token& stop, const ConvergencePoint* coarser) {
  if (!choice.make_float) {
    throw std::invalid_argument("--precision float: " + choice.name +
                                " has no float form (only the explicit methods and xpbd exist in float)");
  }
  const BasicParticleSystem<float> system = scalar_cast<float>(p.system);
  auto integrator = choice.make_float();
  const auto start = std::chrono::steady_clock::now();
  const RunErrors r = run_against<float>(p, system, *integrator, dt, ref, stop);
  pt.wall_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  record_run(pt, r);
  if (pt.diverged) return;
  const Real level = rounding_level(pt.steps, coordinate_magnitude(p), precision_epsilon(Precision::float_precision));
  const bool after_rounding = coarser && coarser->rounding_position;
  if (!after_rounding && pt.error_position < 100 * level) {
    auto exact = choice.make();
    const RunErrors e = run_against<Real>(p, p.system, *exact, dt, ref, stop);
    if (!e.diverged) {
      pt.error_position_double = e.position;
      pt.error_velocity_double = e.velocity;
    }
  }
  pt.rounding_position = rounding_limits(pt.error_position, pt.error_position_double, level);
  pt.rounding_velocity = rounding_limits(pt.error_velocity, pt.error_velocity_double, level);
}

}  // namespace

ConvergencePoint run_convergence_point(const Problem& p, const IntegratorChoice& choice, Real dt,
                                       const ProblemReference& ref, const std::stop_token& stop,
                                       const ConvergencePoint* coarser, Precision precision) {
  ConvergencePoint pt;
  pt.dt = dt;
  if (precision == Precision::float_precision) {
    run_float_point(pt, p, choice, dt, ref, stop, coarser);
    return pt;
  }
  auto integrator = choice.make();
  const auto start = std::chrono::steady_clock::now();
  const RunErrors r = run_against<Real>(p, p.system, *integrator, dt, ref, stop);
  pt.wall_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  record_run(pt, r);
  if (pt.diverged) return pt;
  const Real level = rounding_level(pt.steps, coordinate_magnitude(p));
  // Rerun in long double where the position error (the fitted one) is
  // within 100 times the rounding level; not finer than a point that
  // rounding limits, which limits these too (their truncation error is
  // smaller, their rounding larger), and the finest runs are the costliest.
  // The velocity error takes the rerun's verdict where there is one, else
  // the level's.
  const bool after_rounding = coarser && coarser->rounding_position;
  if (!after_rounding && pt.error_position < 100 * level && choice.make_long_double) {
    try {
      const BasicParticleSystem<long double> system = scalar_cast<long double>(p.system);
      auto extended = choice.make_long_double();
      const RunErrors e = run_against<long double>(p, system, *extended, dt, ref, stop);
      if (!e.diverged) {
        pt.error_position_long_double = e.position;
        pt.error_velocity_long_double = e.velocity;
      }
    } catch (const std::invalid_argument&) {
      // Forces with no long double evaluation: the level alone decides.
    }
  }
  pt.rounding_position = rounding_limits(pt.error_position, pt.error_position_long_double, level);
  pt.rounding_velocity = rounding_limits(pt.error_velocity, pt.error_velocity_long_double, level);
  return pt;
}

namespace {

// Whether the finest point of a ladder measured a larger error than a
// coarser one (a diverged point ends the ladder's fall too: nothing finer
// is asked of it).
bool turned_up(const std::vector<ConvergencePoint>& points) {
  if (points.empty()) return false;
  const ConvergencePoint& last = points.back();
  if (last.diverged || !std::isfinite(last.error_position)) return true;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    if (!points[k].diverged && points[k].error_position < last.error_position) return true;
  }
  return false;
}

}  // namespace

std::vector<Real> convergence_ladder(const Problem& p, const ConvergenceSettings& s) {
  std::vector<Real> dts = s.dts;
  if (dts.empty()) {
    const Real dt_max = s.dt_max ? *s.dt_max : p.run.dt_max;
    const int levels = s.levels ? *s.levels : p.run.levels;
    if (levels < 2) throw std::invalid_argument("--levels: expected at least 2, got " + std::to_string(levels));
    for (int k = 0; k < levels; ++k) dts.push_back(std::ldexp(dt_max, -k));
  }
  const Real span = span_end(p, s) - p.t0;
  if (!std::isfinite(span) || span <= 0) throw std::invalid_argument("--t-end: expected a time after t0");
  if (span < p.run.output_interval) {
    throw std::invalid_argument("--t-end: the span " + number_text(span, 6) + " is shorter than " + p.name +
                                "'s output interval " + number_text(p.run.output_interval, 6));
  }
  // Errors are compared at the output times, so the last of them must be the
  // end of the span: a span that is no multiple of the interval would end the
  // comparison short of it without saying so.
  if (plan_steps(0, span, p.run.output_interval).miss != 0) {
    throw std::invalid_argument("--t-end: the span " + number_text(span, 6) + " is not a multiple of " + p.name +
                                "'s output interval " + number_text(p.run.output_interval, 6) +
                                " (errors are compared at the output times, the last of them at the end)");
  }
  for (Real dt : dts) {
    if (!std::isfinite(dt) || dt <= 0)
      throw std::invalid_argument("--dt: expected a finite value > 0, got " + number_text(dt, 6));
    if (dt > span) {
      throw std::invalid_argument("--dt: " + number_text(dt, 6) + " is longer than the time span " +
                                  number_text(span, 6));
    }
    if (dividing_steps(p.run.output_interval, dt) == 0) {
      throw std::invalid_argument("--dt: " + number_text(dt, 6) + " does not divide " + p.name + "'s output interval " +
                                  number_text(p.run.output_interval, 6) +
                                  " (errors are compared at output times common to the whole ladder)");
    }
  }
  return dts;
}

ConvergenceResult run_convergence(const std::vector<Problem>& problems,
                                  const std::vector<IntegratorChoice>& integrators, const ConvergenceSettings& settings,
                                  const RunControl& control) {
  ConvergenceResult result;
  std::vector<std::vector<Real>> ladders;
  for (const auto& p : problems) ladders.push_back(convergence_ladder(p, settings));  // validate first
  const std::vector<Precision>& precisions = settings.precisions;
  require_precisions(precisions, problems, integrators, settings.float_subset);

  const std::vector<CaseSlot> jobs = study_cases(problems, integrators, precisions, settings.float_subset, control);
  const std::size_t per_precision = problems.size() * integrators.size();
  result.cases.resize(jobs.size());
  result.total_cases = static_cast<std::int64_t>(precisions.size() * per_precision);
  result.cases_per_precision = static_cast<std::int64_t>(per_precision);
  Progress progress("convergence", jobs.size(), control.progress);
  // One reference per problem, shared by every integrator and dt; a case
  // starts as soon as its own problem's reference is there.
  result.references.resize(problems.size());
  const auto solve = [&](std::size_t i) {
    const Problem& p = problems[i];
    result.references[i] = std::make_shared<const ProblemReference>(
        solve_reference(control, p, output_times(p.t0, span_end(p, settings), p.run.output_interval),
                        ReferenceRequest{.name = settings.reference,
                                         .measure_error = true,
                                         .max_steps = settings.reference_max_steps,
                                         .tolerance = settings.reference_tolerance}));
  };
  const auto problem_of = [&](std::size_t n) { return jobs[n].problem; };
  parallel_for_after(problems.size(), jobs.size(), control.jobs, control.stop, solve, problem_of, [&](std::size_t n) {
    const Problem& p = problems[jobs[n].problem];
    const IntegratorChoice& choice = integrators[jobs[n].integrator];
    const ProblemReference& ref = *result.references[jobs[n].problem];
    ConvergenceCase& c = result.cases[n];
    c.case_index = jobs[n].index;
    c.problem = p.name;
    c.integrator = choice.name;
    c.precision = precisions[jobs[n].precision];
    c.expected_order = choice.make()->order_on(p.system);
    c.reference = result.references[jobs[n].problem];
    if (!ref.ok()) {
      c.reference_failure = ref.failure;
    } else {
      for (Real dt : ladders[jobs[n].problem]) {
        const ConvergencePoint* coarser = c.points.empty() ? nullptr : &c.points.back();
        c.points.push_back(run_convergence_point(p, choice, dt, ref, control.stop, coarser, c.precision));
      }
      // A float case's halving ladder goes on until its error turns upward
      // (docs/precision.md: the rounding's growth over more steps overtakes
      // the truncation's fall), for at most float_levels_beyond more dt.
      const bool halving = settings.dts.empty();
      for (int extra = 0; halving && c.precision == Precision::float_precision &&
                          extra < settings.float_levels_beyond && !turned_up(c.points);
           ++extra) {
        const ConvergencePoint& coarser = c.points.back();
        c.points.push_back(run_convergence_point(p, choice, coarser.dt / 2, ref, control.stop, &coarser, c.precision));
      }
      c.fit_position = fit_of(c, false, settings.fit);
      c.fit_velocity = fit_of(c, true, settings.fit);
    }
    progress.advance();
  });
  return result;
}

bool ConvergenceResult::complete() const {
  for (const auto& r : references) {
    if (!r->ok()) return false;
  }
  return true;
}

Table ConvergenceResult::points_table() const {
  Table t;
  t.name = "convergence";
  t.title = "Convergence: global error against dt";
  t.columns = {"problem",
               "integrator",
               "precision",
               "dt",
               "steps",
               "force_evaluations",
               "error_position",
               "error_velocity",
               "local_order",
               "in_fit",
               "status",
               "wall_seconds",
               "reference_error",
               "error_position_long_double",
               "error_position_double"};
  bool any_float = false;
  for (const auto& c : cases) {
    any_float = any_float || c.precision == Precision::float_precision;
    if (!c.reference->ok()) {
      add_row(t, c.case_index,
              {c.problem,
               c.integrator,
               precision_name(c.precision),
               {},
               {},
               {},
               {},
               {},
               {},
               false,
               "reference failed: " + c.reference->failure,
               {},
               {},
               {},
               {}});
      continue;
    }
    const Cell reference_error = c.reference->error.measured() ? Cell{c.reference->error.position} : Cell{};
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const auto& pt = c.points[k];
      Cell local;
      if (k > 0 && !pt.diverged && !c.points[k - 1].diverged && pt.error_position > 0 &&
          c.points[k - 1].error_position > 0) {
        local = std::log(c.points[k - 1].error_position / pt.error_position) / std::log(c.points[k - 1].dt / pt.dt);
      }
      const std::string status = !pt.failure.empty() ? pt.failure
                                 : pt.diverged       ? "diverged at t = " + number_text(pt.diverged_at, 6)
                                                     : "ok";
      add_row(t, c.case_index,
              {c.problem, c.integrator, precision_name(c.precision), pt.dt, pt.steps,
               static_cast<std::int64_t>(pt.force_evaluations), pt.diverged ? Cell{} : Cell{pt.error_position},
               pt.diverged ? Cell{} : Cell{pt.error_velocity}, local, static_cast<bool>(c.fit_position.used[k]), status,
               pt.wall_seconds, reference_error,
               std::isnan(pt.error_position_long_double) ? Cell{} : Cell{pt.error_position_long_double},
               std::isnan(pt.error_position_double) ? Cell{} : Cell{pt.error_position_double}});
    }
  }
  t.notes.push_back("Errors are the maximum over the output times of max_i |x_i - x_ref,i| / L (and |v - v_ref| / V).");
  t.notes.push_back("local_order: log(e[k-1] / e[k]) / log(dt[k-1] / dt[k]) between successive dt.");
  t.notes.push_back(
      "reference_error: the reference's own position error, measured (convergence_fits says how); an error within "
      "100 times it is not the integrator's alone.");
  t.notes.push_back(
      "error_position_long_double: the same run in long double, where the double error is within 100 times the "
      "run's rounding level eps sqrt(n) |x| / L; a double error that differs from it by more than a tenth is left "
      "out of the fit as the integrator's rounding.");
  if (any_float) {
    t.notes.push_back(
        "precision float: the problem's system and initial state rounded to float, stepped in float, compared in "
        "double with the same reference (docs/precision.md). error_position_double: the same run in double, where "
        "the float error is within 100 times float's rounding level (eps = 2^-23); a float error that differs from "
        "it by more than a tenth is left out of the fit as float's rounding.");
  }
  return t;
}

namespace {

// A verdict as a code (for machines: the report reads it) and as a sentence
// (for people), one branch each.
struct Verdict {
  const char* code;
  std::string sentence;
};

Verdict adequacy_of(const ConvergenceCase& c) {
  const ReferenceError& re = c.reference->error;
  if (!c.reference->ok()) return {"reference_failed", "reference failed: " + c.reference->failure};
  if (!re.measured()) return {"unmeasured", "unmeasured: the reference's error is unknown (" + re.method + ")"};
  const std::size_t for_reference = c.fit_position.count(LeftOut::reference);
  if (for_reference == 0) return {"adequate", "adequate: every error is above 100 x the reference's"};
  const std::size_t valid = c.points.size() - c.fit_position.count(LeftOut::diverged);
  return {"inadequate", "INADEQUATE: " + std::to_string(for_reference) + " of " + std::to_string(valid) +
                            " errors are within 100 x the reference's " + number_text(re.position, 6)};
}

Verdict verdict_of(const ConvergenceCase& c) {
  if (!c.reference->ok()) return {"not_measured", "not measured"};
  const OrderFit& f = c.fit_position;
  const std::size_t for_reference = f.count(LeftOut::reference);
  const std::size_t valid = c.points.size() - f.count(LeftOut::diverged);
  if (f.ok) {
    if (std::abs(f.order - c.expected_order) <= 0.3) return {"as_theory", "as theory"};
    return {"differs", "DIFFERS from theory"};
  }
  if (valid > 0 && f.count(LeftOut::rounding) + for_reference == valid && for_reference < valid) {
    return {"exact_to_rounding", "exact to rounding at every dt"};
  }
  if (for_reference > 0) {
    return {"below_reference", "below what the reference resolves at " + std::to_string(for_reference) + " of " +
                                   std::to_string(c.points.size()) + " dt"};
  }
  return {"no_asymptotic_range", "no asymptotic range"};
}

// The smallest position error of the case's ladder, its dt, and whether a
// finer dt measured a larger one (the error turned upward: in float, the
// rounding's growth over more steps took over from the truncation's fall).
struct SmallestError {
  Cell error, dt, turns_up;
};

SmallestError smallest_error(const ConvergenceCase& c) {
  const ConvergencePoint* best = nullptr;
  bool turns_up = false;
  for (const ConvergencePoint& pt : c.points) {  // coarse to fine
    if (pt.diverged || !std::isfinite(pt.error_position)) continue;
    if (best == nullptr || pt.error_position < best->error_position) {
      best = &pt;
      turns_up = false;
    } else {
      turns_up = true;
    }
  }
  if (best == nullptr) return {};
  return {best->error_position, best->dt, turns_up};
}

}  // namespace

Table ConvergenceResult::fits_table() const {
  Table t;
  t.name = "convergence_fits";
  t.title = "Convergence: fitted orders";
  t.columns = {"problem",         "integrator",
               "precision",       "order",
               "expected_order",  "order_velocity",
               "points_used",     "left_out",
               "smallest_error",  "dt_of_smallest_error",
               "error_turns_up",  "reference",
               "reference_error", "reference_error_method",
               "adequacy",        "verdict",
               "verdict_code",    "adequacy_code"};
  for (const auto& c : cases) {
    const ReferenceError& re = c.reference->error;
    const Cell error = re.measured() ? Cell{re.position} : Cell{};
    const Verdict adequacy = adequacy_of(c);
    const Verdict verdict = verdict_of(c);
    if (!c.reference->ok()) {
      add_row(t, c.case_index,
              {c.problem,
               c.integrator,
               precision_name(c.precision),
               {},
               static_cast<std::int64_t>(c.expected_order),
               {},
               {},
               {},
               {},
               {},
               {},
               c.reference->label(),
               {},
               re.method,
               adequacy.sentence,
               verdict.sentence,
               verdict.code,
               adequacy.code});
      continue;
    }
    const OrderFit& f = c.fit_position;
    const auto used = static_cast<std::int64_t>(std::count(f.used.begin(), f.used.end(), true));
    const SmallestError smallest = smallest_error(c);
    add_row(t, c.case_index,
            {c.problem, c.integrator, precision_name(c.precision), f.ok ? Cell{f.order} : Cell{},
             static_cast<std::int64_t>(c.expected_order), c.fit_velocity.ok ? Cell{c.fit_velocity.order} : Cell{}, used,
             f.why, smallest.error, smallest.dt, smallest.turns_up, c.reference->label(), error, re.method,
             adequacy.sentence, verdict.sentence, verdict.code, adequacy.code});
  }
  t.notes.push_back(
      "order: least-squares slope of log error_position against log dt over the asymptotic range (docs/studies.md). "
      "Left out: diverged runs; errors at the integrator's own rounding (within 100 x the rounding level eps sqrt(n) "
      "|x| / L, and off the same run in long double by more than a tenth, or at that level where the method has "
      "no long double form); errors within 100 x the reference's measured error; errors above 0.05 of the scale; then "
      "the coarsest while its local order differs by more than 0.5 from the finest's; "
      "then at most the 4 finest are fitted (the others are listed as coarser than the 4 finest).");
  t.notes.push_back(
      "smallest_error: the smallest position error over the ladder's runs that did not diverge, at "
      "dt_of_smallest_error; error_turns_up: a finer dt measured a larger error, so smallest_error is the floor "
      "the ladder reached (in float, rounding taking over from truncation: docs/precision.md), not only its "
      "finest point.");
  t.notes.push_back(
      "reference_error: the reference's own global position error at the output times, measured as "
      "reference_error_method says (docs/references.md).");
  t.notes.push_back(
      "expected_order: the theory of the scheme as implemented (docs/integrators.md): with "
      "velocity-dependent forces the explicit kicks of the splitting methods make them first order.");
  t.notes.push_back(
      "verdict_code: as_theory (the order within 0.3 of expected_order), differs, exact_to_rounding (every valid "
      "error at the integrator's rounding or the reference's), below_reference (no fit, errors within 100 x the "
      "reference's), no_asymptotic_range, not_measured (the reference failed). adequacy_code: adequate, inadequate "
      "(errors within 100 x the reference's), unmeasured (the reference's error unknown), reference_failed. Each is "
      "one-to-one with the sentence beside it.");
  if (std::any_of(cases.begin(), cases.end(),
                  [](const ConvergenceCase& c) { return c.precision == Precision::float_precision; })) {
    t.notes.push_back(
        "precision: each (problem, integrator, precision) is its own fit. In float the rounding level is float's "
        "(eps = 2^-23) and the rerun that decides whether rounding limits an error is the same run in double, not "
        "long double (docs/precision.md).");
  }
  return t;
}

}  // namespace odeval::runs

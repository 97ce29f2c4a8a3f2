#include "message_number.hpp"

#include <odeval/studies/convergence.hpp>
#include <odeval/studies/interrupt.hpp>
#include <odeval/studies/metrics.hpp>
#include <odeval/studies/parallel.hpp>
#include <odeval/studies/progress.hpp>
#include <odeval/studies/reference_source.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace odeval {

using detail::message_number;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

Real span_end(const Problem& p, const ConvergenceSettings& s) { return s.t_end ? *s.t_end : p.run.t_end; }

// The number of steps of size dt in `interval`, or 0 when dt does not divide it.
std::int64_t steps_in(Real interval, Real dt) {
  const Real ratio = interval / dt;
  const Real n = std::round(ratio);
  return (n >= 1 && std::abs(ratio - n) <= 1e-9 * n) ? static_cast<std::int64_t>(n) : 0;
}

OrderFit fit_of(const ConvergenceCase& c, bool velocity, const OrderFitRule& rule) {
  std::vector<Real> dts, errors;
  std::vector<bool> valid;
  for (const auto& pt : c.points) {
    dts.push_back(pt.dt);
    errors.push_back(velocity ? pt.error_velocity : pt.error_position);
    valid.push_back(!pt.diverged);
  }
  return fit_order(dts, errors, valid, rule);
}

// The floor the fit used for this case (see run_convergence).
Real rule_floor(const ConvergenceCase& c) {
  const Real base = OrderFitRule{}.floor;
  return std::isfinite(c.reference_resolution) ? std::max(base, 100 * c.reference_resolution) : base;
}

}  // namespace

ConvergencePoint run_convergence_point(const Problem& p, const IntegratorChoice& choice, Real dt,
                                       const ProblemReference& ref, const std::stop_token& stop) {
  ConvergencePoint pt;
  pt.dt = dt;
  const std::int64_t every = steps_in(p.run.output_interval, dt);
  const std::int64_t steps = every * static_cast<std::int64_t>(ref.times.size());
  auto integrator = choice.make();
  State s = p.initial;
  const auto start = std::chrono::steady_clock::now();
  Real ep = 0, ev = 0;
  bool blown = false;
  const IntegrationOutcome out = integrate_interruptibly(
      stop, p.system, *integrator, s, p.t0, dt, steps, [&](std::int64_t k, Real, const State& st) {
        // Every step, not only at output times: a blow-up is reported at the
        // step it happens.
        if (excursion(p, st) > kBlowUpExcursion) {
          blown = true;
          return false;
        }
        if (k == 0 || k % every != 0) return true;
        const State& r = ref.states[static_cast<std::size_t>(k / every - 1)];
        ep = std::max(ep, position_error(st, r, p.scales));
        ev = std::max(ev, velocity_error(st, r, p.scales));
        return true;
      });
  pt.wall_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  pt.steps = out.steps;
  pt.force_evaluations = integrator->force_evaluations();
  if (out.diverged || blown) {
    pt.diverged = true;
    pt.diverged_at = out.time;
    pt.failure = out.failure;
    pt.error_position = kNaN;
    pt.error_velocity = kNaN;
  } else {
    pt.error_position = ep;
    pt.error_velocity = ev;
  }
  return pt;
}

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
    throw std::invalid_argument("--t-end: the span " + message_number(span) + " is shorter than " + p.name +
                                "'s output interval " + message_number(p.run.output_interval));
  }
  // Errors are compared at the output times, so the last of them must be the
  // end of the span: a span that is no multiple of the interval would end the
  // comparison short of it without saying so.
  if (plan_steps(0, span, p.run.output_interval).miss != 0) {
    throw std::invalid_argument("--t-end: the span " + message_number(span) + " is not a multiple of " + p.name +
                                "'s output interval " + message_number(p.run.output_interval) +
                                " (errors are compared at the output times, the last of them at the end)");
  }
  for (Real dt : dts) {
    if (!std::isfinite(dt) || dt <= 0)
      throw std::invalid_argument("--dt: expected a finite value > 0, got " + message_number(dt));
    if (dt > span) {
      throw std::invalid_argument("--dt: " + message_number(dt) + " is longer than the time span " +
                                  message_number(span));
    }
    if (steps_in(p.run.output_interval, dt) == 0) {
      throw std::invalid_argument("--dt: " + message_number(dt) + " does not divide " + p.name + "'s output interval " +
                                  message_number(p.run.output_interval) +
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

  struct Job {
    std::size_t problem, integrator;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    for (std::size_t j = 0; j < integrators.size(); ++j) {
      if (in_shard(control, i * integrators.size() + j)) jobs.push_back({i, j});
    }
  }
  result.cases.resize(jobs.size());
  result.total_cases = static_cast<std::int64_t>(problems.size() * integrators.size());
  Progress progress("convergence", jobs.size(), control.progress);
  // One reference per problem, shared by every integrator and dt; a case
  // starts as soon as its own problem's reference is there.
  result.references.resize(problems.size());
  const auto solve = [&](std::size_t i) {
    const Problem& p = problems[i];
    result.references[i] = solve_reference(control, p, output_times(p.t0, span_end(p, settings), p.run.output_interval),
                                           ReferenceRequest{settings.reference, true, settings.reference_max_steps, 0});
  };
  const auto problem_of = [&](std::size_t n) { return jobs[n].problem; };
  parallel_for_after(problems.size(), jobs.size(), control.jobs, control.stop, solve, problem_of, [&](std::size_t n) {
    const Problem& p = problems[jobs[n].problem];
    const IntegratorChoice& choice = integrators[jobs[n].integrator];
    const ProblemReference& ref = result.references[jobs[n].problem];
    ConvergenceCase& c = result.cases[n];
    c.case_index = static_cast<std::int64_t>(jobs[n].problem * integrators.size() + jobs[n].integrator);
    c.problem = p.name;
    c.integrator = choice.name;
    c.expected_order = choice.make()->order_on(p.system);
    c.reference = ref.name + (ref.settings.empty() ? "" : " (" + ref.settings + ")");
    c.second_reference = ref.second_name;
    c.reference_agreement = ref.agreement;
    c.reference_resolution = ref.resolution;
    if (!ref.ok()) {
      c.reference_failure = ref.failure;
    } else {
      for (Real dt : ladders[jobs[n].problem])
        c.points.push_back(run_convergence_point(p, choice, dt, ref, control.stop));
      OrderFitRule rule = settings.fit;
      // The fit never reaches below what the reference can resolve.
      if (std::isfinite(ref.resolution)) rule.floor = std::max(rule.floor, 100 * ref.resolution);
      c.fit_position = fit_of(c, false, rule);
      c.fit_velocity = fit_of(c, true, rule);
    }
    progress.advance();
  });
  return result;
}

bool ConvergenceResult::complete() const {
  for (const auto& r : references) {
    if (!r.ok()) return false;
  }
  return true;
}

Table ConvergenceResult::points_table() const {
  Table t;
  t.name = "convergence";
  t.title = "Convergence: global error against dt";
  t.columns = {"problem",        "integrator",  "dt",     "steps",  "force_evaluations", "error_position",
               "error_velocity", "local_order", "in_fit", "status", "wall_seconds"};
  for (const auto& c : cases) {
    if (!c.reference_failure.empty()) {
      add_row(t, c.case_index,
              {c.problem, c.integrator, {}, {}, {}, {}, {}, {}, false, "reference failed: " + c.reference_failure, {}});
      continue;
    }
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const auto& pt = c.points[k];
      Cell local;
      if (k > 0 && !pt.diverged && !c.points[k - 1].diverged && pt.error_position > 0 &&
          c.points[k - 1].error_position > 0) {
        local = std::log(c.points[k - 1].error_position / pt.error_position) / std::log(c.points[k - 1].dt / pt.dt);
      }
      const std::string status = !pt.failure.empty() ? pt.failure
                                 : pt.diverged       ? "diverged at t = " + message_number(pt.diverged_at)
                                                     : "ok";
      add_row(t, c.case_index,
              {c.problem, c.integrator, pt.dt, pt.steps, static_cast<std::int64_t>(pt.force_evaluations),
               pt.diverged ? Cell{} : Cell{pt.error_position}, pt.diverged ? Cell{} : Cell{pt.error_velocity}, local,
               static_cast<bool>(c.fit_position.used[k]), status, pt.wall_seconds});
    }
  }
  t.notes.push_back("Errors are the maximum over the output times of max_i |x_i - x_ref,i| / L (and |v - v_ref| / V).");
  t.notes.push_back("local_order: log(e[k-1] / e[k]) / log(dt[k-1] / dt[k]) between successive dt.");
  return t;
}

Table ConvergenceResult::fits_table() const {
  Table t;
  t.name = "convergence_fits";
  t.title = "Convergence: fitted orders";
  t.columns = {"problem",          "integrator",          "order",    "expected_order",
               "order_velocity",   "points_used",         "left_out", "reference",
               "second_reference", "reference_agreement", "adequacy", "verdict"};
  for (const auto& c : cases) {
    if (!c.reference_failure.empty()) {
      add_row(t, c.case_index,
              {c.problem,
               c.integrator,
               {},
               static_cast<std::int64_t>(c.expected_order),
               {},
               {},
               {},
               c.reference,
               c.second_reference,
               {},
               "reference failed: " + c.reference_failure,
               "not measured"});
      continue;
    }
    const OrderFit& f = c.fit_position;
    std::int64_t used = 0;
    Real smallest = std::numeric_limits<Real>::infinity();
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      if (f.used[k]) {
        ++used;
        smallest = std::min(smallest, c.points[k].error_position);
      }
    }
    std::string adequacy;
    if (!std::isfinite(c.reference_resolution)) {
      adequacy = "unverified: no second reference";
    } else if (used == 0) {
      adequacy = "-";
    } else if (100 * c.reference_resolution <= smallest) {
      adequacy = "adequate: resolves " + message_number(c.reference_resolution) + ", smallest error fitted " +
                 message_number(smallest);
    } else {
      adequacy = "INADEQUATE: reference resolves only " + message_number(c.reference_resolution) +
                 ", smallest error fitted " + message_number(smallest);
    }
    std::string verdict;
    std::size_t at_floor = 0;
    for (const auto& pt : c.points) at_floor += !pt.diverged && pt.error_position < rule_floor(c);
    const bool exact_reference = c.reference_resolution <= 1e-13;
    if (!f.ok && at_floor == c.points.size() && exact_reference) {
      verdict = "exact to roundoff at every dt";
    } else if (!f.ok && at_floor > 0 && !exact_reference) {
      verdict = "below what the reference resolves at " + std::to_string(at_floor) + " of " +
                std::to_string(c.points.size()) + " dt";
    } else if (!f.ok) {
      verdict = "no asymptotic range";
    } else if (std::abs(f.order - c.expected_order) <= 0.3) {
      verdict = "as theory";
    } else {
      verdict = "DIFFERS from theory";
    }
    add_row(t, c.case_index,
            {c.problem, c.integrator, f.ok ? Cell{f.order} : Cell{}, static_cast<std::int64_t>(c.expected_order),
             c.fit_velocity.ok ? Cell{c.fit_velocity.order} : Cell{}, used, f.why, c.reference, c.second_reference,
             c.reference_agreement, adequacy, verdict});
  }
  t.notes.push_back(
      "order: least-squares slope of log error_position against log dt over the asymptotic range. Left out: diverged "
      "runs; points below the roundoff floor (max(1e-11, 100 x the reference's resolution)); points with an error "
      "above 0.05 of the scale; then the coarsest while its local order differs by more than 0.5 from the finest's; "
      "then at most the 4 finest are fitted (the others are listed as coarser than the 4 finest).");
  t.notes.push_back(
      "expected_order: the theory of the scheme as implemented (DESIGN.md section 3): with "
      "velocity-dependent forces the explicit kicks of the splitting methods make them first order.");
  return t;
}

}  // namespace odeval

#include <odeval/core/number_text.hpp>

#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/advice.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/cost.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/fit.hpp>
#include <odeval/runs/stability.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace odeval::runs {

using execution::IntegratorChoice;
using execution::parallel_for;
using execution::Progress;
using execution::RunControl;
using execution::throw_if_interrupted;
using output::add_row;
using output::Cell;
using output::Table;
using references::coordinate_magnitude;
using references::output_times;
using references::ProblemReference;
using references::ReferenceRequest;
using references::solve_reference;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// The fit is solved for this fraction of the target: a fit that is right to
// a few per cent then still meets the target at its dt (the rounding onto the
// grid only makes the dt smaller), and a miss means the error law really did
// not hold, which the table says. It costs at most 10% of the dt at order 1.
constexpr Real kFitAim = 0.9;

// Energy errors below this (in energy scales) are rounding (drift.cpp).
constexpr Real kEnergyRoundingLevel = 1e-11;

struct KindName {
  AdviceTarget::Kind kind;
  const char* name;
  const char* unit;
};
constexpr KindName kKinds[] = {
    {AdviceTarget::Kind::position, "position", "L"}, {AdviceTarget::Kind::position_metres, "position-m", "m"},
    {AdviceTarget::Kind::velocity, "velocity", "V"}, {AdviceTarget::Kind::velocity_metres_s, "velocity-mps", "m/s"},
    {AdviceTarget::Kind::energy, "energy", "E_s"},
};

const KindName& kind_name(AdviceTarget::Kind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k;
  }
  return kKinds[0];
}

Real span_end(const Problem& p, const AdviceSettings& s) {
  if (s.t_end) return *s.t_end;
  return s.target.is_energy() ? p.run.drift_t_end : p.run.t_end;
}

// The smallest n >= 1 with grid / n <= dt (a few ulps of slack, so that a
// dt computed as grid / n maps back to n).
std::int64_t steps_for(Real grid, Real dt) {
  const Real ratio = grid / dt;
  const Real n = std::ceil(ratio * (1 - 8 * std::numeric_limits<Real>::epsilon()));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

// One advice case: the ladder, the fit, the verification and, where needed,
// the bisection (advice.hpp).
class CaseAdvisor {
 public:
  // `floor`: errors below it are the reference's (or rounding), out of the fit.
  CaseAdvisor(const Problem& p, const IntegratorChoice& choice, Precision precision, const AdviceSettings& s,
              const ProblemReference* ref, Real floor, const std::stop_token& stop)
      : p_(p), choice_(choice), s_(s), ref_(ref), floor_(floor), stop_(stop) {
    c_.problem = p.name;
    c_.integrator = choice.name;
    c_.precision = precision;
    c_.span = span_end(p, s) - p.t0;
    c_.target = s.target.scaled(p);
    if (ref) c_.reference_error = s.target.is_velocity() ? ref->error.velocity : ref->error.position;
    c_.grid = s.target.is_energy() ? c_.span : p.run.output_interval;
    // The steps of a run at grid / n: n a grid interval.
    intervals_ = s.target.is_energy() ? 1 : static_cast<std::int64_t>(std::llround(c_.span / c_.grid));
    n_max_ = std::max<std::int64_t>(1, s.max_steps / intervals_);
  }

  AdviceCase run() {
    c_.stable_dt = largest_stable_dt();
    if (!c_.stable_dt) {
      c_.status = "no stable dt over the span: nothing to recommend";
      c_.status_code = "no_stable_dt";
      return c_;
    }
    n_stable_ = steps_for(c_.grid, *c_.stable_dt);
    if (n_stable_ > n_max_) {
      c_.status = "stable only below dt = " + number_text(*c_.stable_dt, 6) + ", beyond the step limit (" +
                  std::to_string(s_.max_steps) + " steps)";
      c_.status_code = "stable_beyond_step_limit";
      return c_;
    }
    bracket();
    fit();
    if (rounding_floor_) {
      // No dt meets the target: a finer one only adds rounding.
      const AdvicePoint& b = *c_.best();
      c_.status = std::string("not reachable in ") + precision_name(c_.precision) + "; the best is " +
                  number_text(b.error, 6) + " at dt = " + number_text(b.dt, 6) +
                  "; finer dt measured larger errors, float's rounding";
      c_.status_code = "not_reachable_in_float";
      return c_;
    }
    std::optional<std::int64_t> n_fit;
    bool capped = false;
    if (c_.fit_dt) {
      n_fit = steps_for(c_.grid, *c_.fit_dt);
      if (*n_fit < n_stable_) {
        n_fit = n_stable_;
        capped = true;
      }
      if (*n_fit > n_max_) n_fit.reset();
    }
    bool fit_held = false;
    if (n_fit) fit_held = measure(*n_fit, "verify").meets(c_.target);
    if (!met()) {
      c_.status = "not met down to dt = " + number_text(c_.grid / static_cast<Real>(n_max_), 6) + " (" +
                  std::to_string(s_.max_steps) + " steps, --max-steps)" +
                  (c_.fit_dt ? "; the fit asks for dt = " + number_text(*c_.fit_dt, 6) : "");
      c_.status_code = "not_met";
      return c_;
    }
    std::string how;
    if (!c_.fit_ok) {
      how = "no fit (" + c_.fit_why + "): bisected between the ladder's dt";
      c_.status_code = "no_fit";
      bisect();
    } else if (!n_fit) {
      how = "the fit's dt is beyond the step limit: the finest dt that meets it";
      c_.status_code = "fit_beyond_step_limit";
    } else if (!fit_held) {
      const AdvicePoint& v = at(*n_fit);
      const std::string error = v.diverged ? v.failure : "the error is " + number_text(v.error, 6);
      how = capped ? "FIT DID NOT HOLD: it asks for dt = " + number_text(*c_.fit_dt, 6) +
                         ", beyond the stability limit; at " + "the limit's dt = " + number_text(v.dt, 6) + " " +
                         error + "; bisected"
                   : "FIT DID NOT HOLD: at its dt = " + number_text(v.dt, 6) + " " + error + "; bisected";
      c_.status_code = "fit_did_not_hold";
      bisect();
    } else if (capped) {
      how = "at the stability limit: the fit asks for dt = " + number_text(*c_.fit_dt, 6) + ", beyond it";
      c_.status_code = "at_stability_limit";
    } else {
      how = "fit held";
      c_.status_code = "fit_held";
    }
    const std::int64_t n = *smallest_meeting();
    c_.recommended = index_.at(n);
    if (fit_held && n < *n_fit) how += "; a coarser ladder dt meets it too";
    if (n == n_stable_ && !(capped && fit_held)) how += "; at the stability limit";
    if (n == 1 && !s_.target.is_energy()) how += "; dt is the output interval, the largest the error is measured at";
    c_.status = how;
    return c_;
  }

 private:
  // The stability study's contiguous limit over this case's span. Where no
  // h is stable in theory (explicit Euler without damping) the study says
  // "none", but over a finite span the figure it bisected holds.
  std::optional<Real> largest_stable_dt() const {
    StabilitySettings ss;
    ss.periods = c_.span / p_.scales.time;
    ss.precisions = {c_.precision};  // a float case's cap is its float runs' limit
    RunControl one;
    one.stop = stop_;
    const StabilityCase c = run_stability({p_}, {choice_}, ss, one).cases.at(0);
    return c.largest_stable_dt ? c.largest_stable_dt : c.finite_span_dt;
  }

  const AdvicePoint& at(std::int64_t n) const { return c_.points[index_.at(n)]; }

  // What a run that did not finish says: its own failure (a step that
  // threw), or where it blew up.
  static std::string failure_text(bool diverged, const std::string& failure, Real diverged_at) {
    if (!diverged) return "";
    return failure.empty() ? "diverged at t = " + number_text(diverged_at, 6) : failure;
  }

  // The run at dt = grid / n (once).
  const AdvicePoint& measure(std::int64_t n, const std::string& role) {
    if (const auto it = index_.find(n); it != index_.end()) return c_.points[it->second];
    throw_if_interrupted(stop_);
    const Real dt = c_.grid / static_cast<Real>(n);
    AdvicePoint pt;
    pt.role = role;
    pt.dt = dt;
    if (s_.target.is_energy()) {
      DriftSettings ds;
      ds.dts = {dt};
      ds.t_end = p_.t0 + c_.span;
      ds.position_error = false;
      ds.precisions = {c_.precision};
      RunControl one;
      one.stop = stop_;
      const DriftCase d = run_drift({p_}, {choice_}, ds, one).cases.at(0);
      pt.steps = d.steps;
      pt.force_evaluations = d.force_evaluations;
      pt.linear_algebra = d.linear_algebra;
      pt.diverged = d.diverged;
      pt.error = d.diverged ? kNaN : d.max_energy_error;
      pt.failure = failure_text(d.diverged, d.failure, d.diverged_at);
      pt.wall_seconds = d.wall_seconds;
      // An energy error within 100 times the rounding level is rounding; in
      // float (whose level is 2^29 times double's) only where the same run
      // in double differs from it by more than a tenth, as a convergence
      // point's (run_convergence_point).
      const Real level = rounding_level(pt.steps, coordinate_magnitude(p_), precision_epsilon(c_.precision));
      pt.rounding = !pt.diverged && pt.error < 100 * level;
      if (pt.rounding && c_.precision == Precision::float_precision) {
        ds.precisions = {Precision::double_precision};
        const DriftCase twin = run_drift({p_}, {choice_}, ds, one).cases.at(0);
        pt.rounding = twin.diverged || std::abs(pt.error - twin.max_energy_error) > pt.error / 10;
      }
    } else {
      const ConvergencePoint cp = run_convergence_point(p_, choice_, dt, *ref_, stop_, nullptr, c_.precision);
      pt.steps = cp.steps;
      pt.force_evaluations = cp.force_evaluations;
      pt.linear_algebra = cp.linear_algebra;
      pt.diverged = cp.diverged;
      pt.error = s_.target.is_velocity() ? cp.error_velocity : cp.error_position;
      pt.rounding = s_.target.is_velocity() ? cp.rounding_velocity : cp.rounding_position;
      pt.failure = failure_text(cp.diverged, cp.failure, cp.diverged_at);
      pt.wall_seconds = cp.wall_seconds;
    }
    index_[n] = c_.points.size();
    c_.points.push_back(pt);
    return c_.points.back();
  }

  bool met() const { return smallest_meeting().has_value(); }

  // The largest dt measured that meets the target (the smallest n).
  std::optional<std::int64_t> smallest_meeting() const {
    for (const auto& [n, i] : index_) {
      if (c_.points[i].meets(c_.target)) return n;
    }
    return std::nullopt;
  }

  // From the problem's own dt, coarser while the target is met (down to the
  // stability limit), else finer until it is met (down to the step limit, or
  // in float to the rounding floor: rounding_floor_reached); then one level
  // finer than the first dt that meets it, so that the fit has points on
  // both sides of the target.
  void bracket() {
    const Real own = s_.target.is_energy() ? p_.run.drift_dt : p_.run.dt_max;
    std::int64_t n = std::clamp(steps_for(c_.grid, own), n_stable_, n_max_);
    if (measure(n, "ladder").meets(c_.target)) {
      while (n > n_stable_) {
        // Halving n, rounded up: each dt at most twice the last.
        const std::int64_t coarser = std::max(n_stable_, (n + 1) / 2);
        if (!measure(coarser, "ladder").meets(c_.target)) break;
        n = coarser;
      }
    } else {
      while (!at(n).meets(c_.target) && 2 * n <= n_max_) {
        n *= 2;
        measure(n, "ladder");
        if (rounding_floor_reached(n)) {
          rounding_floor_ = true;
          return;
        }
      }
    }
    if (at(n).meets(c_.target) && 2 * n <= n_max_) measure(2 * n, "ladder");
  }

  // In float, whether the ladder has passed the error's minimum, as
  // docs/precision.md predicts (truncation falls as h^p, rounding grows as
  // h^(-1/2), then h^(-3/2)): its finest two dt, n and n / 2, both finer
  // than the run with the smallest error, both measured larger errors. Two,
  // not one: near the minimum a random walk of roundings can measure one
  // finer dt larger by chance. Not applied in double, whose floor is 2^-29
  // times smaller in the walk (velocity Verlet on the spring: about 3e-12 L
  // at dt = 1.4e-6); a double target below it ends as not met at
  // --max-steps.
  bool rounding_floor_reached(std::int64_t n) const {
    if (c_.precision != Precision::float_precision || n % 2 != 0) return false;
    const AdvicePoint* b = c_.best();
    const auto larger = [&](std::int64_t k) {
      const auto it = index_.find(k);
      if (it == index_.end()) return false;
      const AdvicePoint& pt = c_.points[it->second];
      return !pt.diverged && pt.dt < b->dt && pt.error > b->error;
    };
    return b != nullptr && larger(n) && larger(n / 2);
  }

  // C h^p over the asymptotic range of the ladder (fit_order's rule).
  void fit() {
    std::vector<LadderPoint> ladder;
    std::vector<std::size_t> which;
    for (auto it = index_.begin(); it != index_.end(); ++it) {  // coarse to fine
      const AdvicePoint& pt = c_.points[it->second];
      // The point's own finding: run_convergence_point's, or the energy
      // run's (above).
      ladder.push_back({pt.dt, pt.error, !pt.diverged, pt.rounding});
      which.push_back(it->second);
    }
    OrderFitRule rule;
    rule.reference_floor = floor_;
    const OrderFit f = fit_order(ladder, rule);
    c_.fit_why = f.why;
    if (!f.ok || !(f.order > Real{0.2})) {
      if (f.ok) c_.fit_why = "the error does not fall with dt (order " + number_text(f.order, 6) + ")";
      return;
    }
    Real sum = 0;
    int used = 0;
    for (std::size_t k = 0; k < ladder.size(); ++k) {
      if (!f.used[k]) continue;
      c_.points[which[k]].in_fit = true;
      sum += std::log(ladder[k].error) - f.order * std::log(ladder[k].dt);
      ++used;
    }
    c_.fit_ok = true;
    c_.order = f.order;
    c_.constant = std::exp(sum / used);
    c_.fit_dt = std::pow(kFitAim * c_.target / c_.constant, 1 / c_.order);
  }

  // Bisects over n between the largest dt seen to meet the target and the
  // next coarser one seen to miss it, until they are neighbours on the grid,
  // within 5% or out of runs.
  void bisect() {
    for (int run = 0; run < s_.max_bisections; ++run) {
      const std::int64_t good = *smallest_meeting();
      std::int64_t bad = 0;
      for (const auto& [n, i] : index_) {
        if (n < good && !c_.points[i].meets(c_.target)) bad = n;
      }
      if (bad == 0 || good - bad <= 1 || static_cast<Real>(good) <= Real{1.05} * static_cast<Real>(bad)) return;
      measure(bad + (good - bad) / 2, "bisect");
    }
  }

  const Problem& p_;
  const IntegratorChoice& choice_;
  const AdviceSettings& s_;
  const ProblemReference* ref_;
  Real floor_;
  std::stop_token stop_;
  AdviceCase c_;
  std::map<std::int64_t, std::size_t> index_;  // n -> points
  std::int64_t intervals_ = 1;
  std::int64_t n_max_ = 1;
  std::int64_t n_stable_ = 1;
  bool rounding_floor_ = false;  // rounding_floor_reached before the target was met
};

}  // namespace

const AdvicePoint* AdviceCase::best() const {
  const AdvicePoint* b = nullptr;
  for (const AdvicePoint& pt : points) {
    if (!pt.diverged && std::isfinite(pt.error) && (b == nullptr || pt.error < b->error)) b = &pt;
  }
  return b;
}

Real AdviceTarget::scaled(const Problem& p) const {
  switch (kind) {
    case Kind::position_metres:
      return value / p.scales.length;
    case Kind::velocity_metres_s:
      return value / p.scales.velocity;
    default:
      return value;
  }
}

std::string AdviceTarget::text() const {
  const KindName& k = kind_name(kind);
  std::string what = k.name;
  if (const auto dash = what.find('-'); dash != std::string::npos) what.resize(dash);
  return what + " <= " + number_text(value, 6) + " " + k.unit;
}

AdviceTarget parse_advice_target(const std::string& text) {
  std::string accepted;
  for (const auto& k : kKinds) accepted += std::string(accepted.empty() ? "" : ", ") + k.name;
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--target '" + text + "': " + why + " (expected KIND=VALUE, KIND one of " + accepted +
                                 ", VALUE a number > 0, e.g. position=1e-3)");
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw bad("no '='");
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  AdviceTarget t;
  bool known = false;
  for (const auto& k : kKinds) {
    if (name == k.name) {
      t.kind = k.kind;
      known = true;
    }
  }
  if (!known) throw bad("unknown kind '" + name + "'");
  std::size_t used = 0;
  try {
    t.value = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(t.value) || t.value <= 0) {
    throw bad("'" + value + "' is not a number > 0");
  }
  return t;
}

AdviceResult run_advice(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                        const AdviceSettings& settings, const RunControl& control) {
  AdviceResult result;
  result.target = settings.target;
  const bool energy = settings.target.is_energy();
  for (const auto& p : problems) {
    const Real span = span_end(p, settings) - p.t0;
    if (!std::isfinite(span) || span <= 0) throw std::invalid_argument("--t-end: expected a time after t0");
    if (!energy) {
      // As the convergence study: errors at the output times, the last of them the end.
      if (span < p.run.output_interval || plan_steps(0, span, p.run.output_interval).miss != 0) {
        throw std::invalid_argument("--t-end: the span " + number_text(span, 6) + " is not a multiple of " + p.name +
                                    "'s output interval " + number_text(p.run.output_interval, 6));
      }
    }
    if (energy && !(settings.target.value > kEnergyRoundingLevel)) {
      throw std::invalid_argument("--target " + settings.target.text() + ": at or below the rounding level of " +
                                  "energy errors, " + number_text(kEnergyRoundingLevel, 6) + " E_s");
    }
  }
  if (settings.max_steps < 1) throw std::invalid_argument("--max-steps: expected at least 1");
  const std::vector<Precision>& precisions = settings.precisions;
  require_precisions(precisions, problems, integrators);

  // One reference per problem at its output times, as the convergence study's.
  std::vector<ProblemReference> refs(problems.size());
  if (!energy) {
    parallel_for(problems.size(), control.jobs, control.stop, [&](std::size_t i) {
      const Problem& p = problems[i];
      refs[i] = solve_reference(control, p, output_times(p.t0, span_end(p, settings), p.run.output_interval),
                                ReferenceRequest{.measure_error = true});
    });
  }
  // Errors within 100 times the reference's measured error are out of the
  // fits, and no target may ask for one.
  std::vector<Real> floors(problems.size(), 0);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (energy) continue;
    if (!refs[i].ok()) {
      result.reference_failures.push_back(problems[i].name + ": " + refs[i].failure);
      continue;
    }
    if (refs[i].error.measured()) {
      floors[i] = 100 * (settings.target.is_velocity() ? refs[i].error.velocity : refs[i].error.position);
    }
    if (!(settings.target.scaled(problems[i]) > floors[i])) {
      throw std::invalid_argument("--target " + settings.target.text() + ": below what " + problems[i].name +
                                  "'s reference resolves (errors under " + number_text(floors[i], 6) +
                                  " in scaled units are the reference's own)");
    }
  }

  // A problem whose reference failed has no cases (its numbers unused).
  std::vector<CaseSlot> jobs;
  for (const CaseSlot& c : study_cases(problems, integrators, precisions, {}, control)) {
    if (energy || refs[c.problem].ok()) jobs.push_back(c);
  }
  result.cases.resize(jobs.size());
  Progress progress("advise", jobs.size(), control.progress);
  parallel_for(jobs.size(), control.jobs, control.stop, [&](std::size_t n) {
    const CaseSlot& job = jobs[n];
    CaseAdvisor advisor(problems[job.problem], integrators[job.integrator], precisions[job.precision], settings,
                        energy ? nullptr : &refs[job.problem], energy ? kEnergyRoundingLevel : floors[job.problem],
                        control.stop);
    result.cases[n] = advisor.run();
    result.cases[n].case_index = job.index;
    progress.advance();
  });
  if (!energy) result.references = std::move(refs);
  return result;
}

namespace {

// A run's cost (cost.hpp): its force evaluations, plus its linear algebra
// where it was measured.
RunCost point_cost(const AdvicePoint& pt) {
  if (pt.linear_algebra) return integrator_cost(pt.force_evaluations, *pt.linear_algebra);
  RunCost c;
  c.force_evaluations = static_cast<std::int64_t>(pt.force_evaluations);
  c.work = static_cast<Real>(pt.force_evaluations);
  return c;
}

// Per problem and precision, the integrator whose recommendation costs the
// least work.
using ProblemPrecision = std::pair<std::string, Precision>;
std::map<ProblemPrecision, std::string> cheapest(const std::vector<AdviceCase>& cases) {
  std::map<ProblemPrecision, std::pair<Real, std::string>> best;
  for (const auto& c : cases) {
    const AdvicePoint* r = c.recommendation();
    if (!r) continue;
    const Real work = point_cost(*r).work;
    auto [it, fresh] = best.try_emplace({c.problem, c.precision}, work, c.integrator);
    if (!fresh && work < it->second.first) it->second = {work, c.integrator};
  }
  std::map<ProblemPrecision, std::string> names;
  for (const auto& [key, b] : best) names[key] = b.second;
  return names;
}

bool any_float(const std::vector<AdviceCase>& cases) {
  return std::any_of(cases.begin(), cases.end(),
                     [](const AdviceCase& c) { return c.precision == Precision::float_precision; });
}

}  // namespace

Table AdviceResult::table() const {
  Table t;
  t.name = "advice";
  t.title = "dt advice: the largest dt that meets " + target.text();
  t.columns = {"problem",  "integrator", "precision", "target", "order",
               "constant", "fit_dt",     "stable_dt", "dt",     "steps"};
  const std::vector<std::string> cost = cost_columns();
  t.columns.insert(t.columns.end(), cost.begin(), cost.end());
  for (const char* c : {"wall_seconds", "achieved_error", "predicted_error", "best_error", "dt_of_best_error",
                        "cheapest", "runs", "status", "reference_error", "status_code"}) {
    t.columns.push_back(c);
  }
  const auto best = cheapest(cases);
  for (const auto& c : cases) {
    const AdvicePoint* r = c.recommendation();
    const AdvicePoint* smallest = c.best();
    const auto b = best.find({c.problem, c.precision});
    std::vector<Cell> row = {c.problem,
                             c.integrator,
                             precision_name(c.precision),
                             c.target,
                             c.fit_ok ? Cell{c.order} : Cell{},
                             c.fit_ok ? Cell{c.constant} : Cell{},
                             c.fit_dt ? Cell{*c.fit_dt} : Cell{},
                             c.stable_dt ? Cell{*c.stable_dt} : Cell{std::string("none")},
                             r ? Cell{r->dt} : Cell{},
                             r ? Cell{r->steps} : Cell{}};
    if (r) {
      const std::vector<Cell> cells = cost_cells(point_cost(*r));
      row.insert(row.end(), cells.begin(), cells.end());
    } else {
      row.insert(row.end(), cost.size(), Cell{});
    }
    row.insert(row.end(),
               {r ? Cell{r->wall_seconds} : Cell{}, r ? Cell{r->error} : Cell{},
                r && c.fit_ok ? Cell{c.constant * std::pow(r->dt, c.order)} : Cell{},
                smallest ? Cell{smallest->error} : Cell{}, smallest ? Cell{smallest->dt} : Cell{},
                b != best.end() && b->second == c.integrator, static_cast<std::int64_t>(c.points.size()), c.status,
                std::isfinite(c.reference_error) ? Cell{c.reference_error} : Cell{}, c.status_code});
    add_row(t, c.case_index, std::move(row));
  }
  for (const auto& f : reference_failures) t.notes.push_back("Not measured: the reference failed on " + f + ".");
  t.notes.push_back(
      "target: in the problem's scales (L, V, E_s; an absolute target divided by its scale). Position and velocity "
      "errors are the maximum over the output times, as in the convergence study, so every dt tried divides the "
      "output interval; the energy error is the drift study's maximum sampled |E + W - E0| / E_s over the span, "
      "every dt dividing the span.");
  t.notes.push_back(
      "order, constant: the fit error = C dt^p over the ladder's asymptotic range; fit_dt: where it meets 0.9 of the "
      "target (a margin for the fit's own error); predicted_error: the fit at dt, beside the achieved_error. "
      "dt: the recommendation, the largest dt run that met the target (achieved_error), never above stable_dt, the "
      "largest dt below which every dt is stable over the span (stability study; islands above it are not used). "
      "force_evaluations, jacobian_evaluations, factorisations, "
      "linear_solves: its cost over the span, the last three an implicit method's linear algebra, each weighted by "
      "its measured cost in force evaluations (jacobian_cost, factorisation_cost, solve_cost: measured in that run) "
      "into work; wall_seconds beside it; cheapest: the least work on the problem. reference_error: the "
      "reference's measured error in the target's metric; no target may lie within 100 times it.");
  t.notes.push_back(
      "status: \"fit held\" when the run at the fit's dt met the target; \"at the stability limit\" when the fit's dt "
      "lies beyond it and the run at the limit met the target; \"FIT DID NOT HOLD\" or \"no fit\" when the run "
      "missed or there was no fit, and the dt was bisected between runs that met and missed the target.");
  t.notes.push_back(
      "status_code: the status's first part as a code, one-to-one: fit_held, at_stability_limit, fit_did_not_hold, "
      "no_fit, fit_beyond_step_limit (the fit's dt is beyond --max-steps; the finest dt that meets the target), "
      "not_met (no dt down to --max-steps met it), no_stable_dt, stable_beyond_step_limit, not_reachable_in_float. "
      "best_error, dt_of_best_error: the smallest error of the case's runs that did not diverge, and its dt.");
  if (any_float(cases)) {
    t.notes.push_back(
        "precision float: every run of the case steps the problem rounded to float, measured in double against the "
        "same reference (docs/precision.md); stable_dt is double's. Float's rounding makes the error rise again "
        "below an optimum dt: where two successive finer ladder dt both measured larger errors than the smallest "
        "before the target was met, the target is not reachable in float (not_reachable_in_float), and "
        "best_error at dt_of_best_error is the floor the ladder found.");
  }
  return t;
}

Table AdviceResult::points_table() const {
  Table t;
  t.name = "advice_points";
  t.title = "dt advice: every run, error against cost";
  t.columns = {"problem", "integrator", "precision",   "dt",     "steps",  "force_evaluations", "work", "error",
               "target",  "role",       "recommended", "in_fit", "status", "wall_seconds"};
  for (const auto& c : cases) {
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const AdvicePoint& pt = c.points[k];
      add_row(t, c.case_index,
              {c.problem, c.integrator, precision_name(c.precision), pt.dt, pt.steps,
               static_cast<std::int64_t>(pt.force_evaluations), point_cost(pt).work,
               pt.diverged ? Cell{} : Cell{pt.error}, c.target, pt.role, c.recommended && *c.recommended == k,
               pt.in_fit, pt.diverged ? pt.failure : (pt.meets(c.target) ? "meets" : "misses"), pt.wall_seconds});
    }
  }
  t.notes.push_back(
      "role: ladder (bracketing the target), verify (the fit's dt), bisect (where the fit did not hold).");
  return t;
}

}  // namespace odeval::runs

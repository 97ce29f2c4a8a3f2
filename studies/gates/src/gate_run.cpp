#include <odeval/core/number_text.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/gates/gate_run.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/stability.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace odeval::gates {

using execution::IntegratorChoice;
using execution::parallel_for;
using execution::RunControl;
using output::Table;
using references::output_times;
using references::ProblemReference;
using references::reference_difference;
using references::ReferenceDifference;
using references::ReferenceRequest;
using references::solve_reference;
using runs::ConvergenceCase;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::DriftCase;
using runs::DriftResult;
using runs::DriftSample;
using runs::DriftSettings;
using runs::OrderFit;
using runs::run_convergence;
using runs::run_drift;
using runs::run_stability;
using runs::StabilityCase;
using runs::StabilityResult;
using runs::StabilitySettings;

namespace {

using Clock = std::chrono::steady_clock;

Real seconds_since(Clock::time_point start) { return std::chrono::duration<Real>(Clock::now() - start).count(); }

// The runs the gates read. Each kind is keyed by what determines its
// result, so that gates reading the same run share it; the integrators of
// one key run together, sharing the reference solution.
struct ConvergenceKey {
  std::string problem;
  runs::Precision precision;
  Real dt_max;
  int levels;
  Real t_end;
  auto operator<=>(const ConvergenceKey&) const = default;
};
struct DriftKey {
  std::string problem;
  runs::Precision precision;
  Real dt;
  Real t_end;
  auto operator<=>(const DriftKey&) const = default;
};
struct StabilityKey {
  std::string problem;
  runs::Precision precision;
  Real periods;
  auto operator<=>(const StabilityKey&) const = default;
};
struct ReferenceKey {
  std::string problem;
  std::string reference;
  Real periods;
  auto operator<=>(const ReferenceKey&) const = default;
};

template <class Result>
struct Run {
  std::set<std::string> integrators;
  bool position_error = false;  // drift runs: compare against the reference
  Result result;
  Real seconds = 0;
};

struct ReferenceCheck {
  Real error_position = 0;
  Real error_velocity = 0;
  std::string failure;
  std::string against;
};

class Plan {
 public:
  Plan(const GateFile& file, const GateEnvironment& env) : env_(env) {
    for (const Gate& g : file.gates) add(g);
  }

  void run(const RunControl& control) {
    // Each run is one task on one thread; they share the reference source.
    RunControl single;
    single.references = control.references;
    single.stop = control.stop;
    std::vector<std::function<void()>> tasks;
    // Each run fills its result and the wall time it took.
    const auto timed = [&tasks](auto* run, auto&& compute) {
      tasks.emplace_back([run, compute] {
        const auto start = Clock::now();
        run->result = compute();
        run->seconds = seconds_since(start);
      });
    };
    for (auto& [key, r] : convergence_) {
      ConvergenceSettings s;
      s.dt_max = key.dt_max;
      s.levels = key.levels;
      s.t_end = key.t_end;
      s.precisions = {key.precision};
      timed(&r, [this, key = key, s, r = &r, single] {
        return run_convergence({problem(key.problem)}, choices(r->integrators), s, single);
      });
    }
    for (auto& [key, r] : drift_) {
      DriftSettings s;
      s.precisions = {key.precision};
      s.dts = {key.dt};
      s.t_end = key.t_end;
      s.position_error = r.position_error;
      timed(&r, [this, key = key, s, r = &r, single] {
        return run_drift({problem(key.problem)}, choices(r->integrators), s, single);
      });
    }
    for (auto& [key, r] : stability_) {
      StabilitySettings s;
      s.precisions = {key.precision};
      s.periods = key.periods;
      timed(&r, [this, key = key, s, r = &r, single] {
        return run_stability({problem(key.problem)}, choices(r->integrators), s, single);
      });
    }
    for (auto& [key, r] : references_) {
      timed(&r, [this, key = key, single] {
        return check_reference(single, problem(key.problem), key.reference, key.periods);
      });
    }
    // Longest first would balance better, but the order of the file is a
    // good enough proxy and keeps the schedule easy to reason about.
    parallel_for(tasks.size(), control.jobs, control.stop, [&](std::size_t i) { tasks[i](); });
  }

  [[nodiscard]] GateResult evaluate(const Gate& g) const;

 private:
  const GateEnvironment& env_;
  std::map<ConvergenceKey, Run<ConvergenceResult>> convergence_;
  std::map<DriftKey, Run<DriftResult>> drift_;
  std::map<StabilityKey, Run<StabilityResult>> stability_;
  std::map<ReferenceKey, Run<ReferenceCheck>> references_;
  // Problems are built once, before the runs, and only read by them.
  std::map<std::string, Problem> problems_;

  const Problem& problem(const std::string& name) const { return problems_.at(name); }

  std::vector<IntegratorChoice> choices(const std::set<std::string>& names) const {
    std::vector<IntegratorChoice> out;
    for (const auto& c : env_.integrators) {
      if (names.count(c.name)) out.push_back(c);
    }
    return out;
  }

  const Problem& load(const std::string& name) {
    auto it = problems_.find(name);
    if (it == problems_.end()) it = problems_.emplace(name, env_.problem(name)).first;
    return it->second;
  }

  static Real drift_end(const Problem& p, const GateSpan& span) {
    if (span.t_end) return *span.t_end;
    if (span.periods) return p.t0 + *span.periods * p.scales.time;
    return p.run.drift_t_end;
  }

  ConvergenceKey convergence_key(const Gate& g) const {
    const ConvergenceSettings s = convergence_settings(g, problem(g.problem));
    return {g.problem, g.precision, *s.dt_max, *s.levels, *s.t_end};
  }
  DriftKey drift_key(const Gate& g) const {
    return {g.problem, g.precision, *g.dt, drift_end(problem(g.problem), g.span)};
  }
  StabilityKey stability_key(const Gate& g) const {
    const Problem& p = problem(g.problem);
    return {g.problem, g.precision, g.span.periods.value_or((drift_end(p, g.span) - p.t0) / p.scales.time)};
  }
  ReferenceKey reference_key(const Gate& g) const {
    const Problem& p = problem(g.problem);
    const Real periods = g.span.t_end ? (*g.span.t_end - p.t0) / p.scales.time : g.span.periods.value_or(10);
    return {g.problem, g.reference, periods};
  }

  void add(const Gate& g) {
    load(g.problem);
    switch (g.metric) {
      case GateMetric::order:
        convergence_[convergence_key(g)].integrators.insert(g.integrator);
        break;
      case GateMetric::energy_error:
      case GateMetric::drift_class:
      case GateMetric::momentum_drift:
      case GateMetric::angular_momentum_drift:
      case GateMetric::position_error:
      case GateMetric::energy_rate:
      case GateMetric::energy_change_mean:
      case GateMetric::position_bias:
      case GateMetric::phase_error: {
        auto& r = drift_[drift_key(g)];
        r.integrators.insert(g.integrator);
        r.position_error = r.position_error || g.metric == GateMetric::position_error ||
                           g.metric == GateMetric::position_bias || g.metric == GateMetric::phase_error;
        break;
      }
      case GateMetric::stable_dt:
        stability_[stability_key(g)].integrators.insert(g.integrator);
        break;
      case GateMetric::reference_agreement:
        references_[reference_key(g)];
        break;
    }
  }

  // The reference against the closed form at 197 output times, a count not
  // commensurate with any period (as `odeval crosscheck`).
  static ReferenceCheck check_reference(const RunControl& control, const Problem& p, const std::string& name,
                                        Real periods) {
    ReferenceCheck out;
    out.against = "closed-form";
    const Real span = periods * p.scales.time;
    const std::vector<Real> times = output_times(p.t0, p.t0 + span, span / 197);
    const ProblemReference truth = solve_reference(control, p, times, ReferenceRequest{"closed-form"});
    const ProblemReference r = solve_reference(control, p, times, ReferenceRequest{name});
    if (!r.ok() || !truth.ok()) {
      out.failure = r.ok() ? truth.failure : r.failure;
      return out;
    }
    const ReferenceDifference d = reference_difference(r, truth, p.scales);
    out.error_position = d.position;
    out.error_velocity = d.velocity;
    return out;
  }
};

template <class Case>
const Case* find_case(const std::vector<Case>& cases, const std::string& integrator) {
  for (const auto& c : cases) {
    if (c.integrator == integrator) return &c;
  }
  throw std::logic_error("gates: no run of '" + integrator + "' where one was planned");
}

void judge_at_most(GateResult& r, Real measured, Real bound) {
  r.measured = measured;
  r.measured_text = std::isfinite(measured) ? number_text(measured, 5) : "not finite";
  r.pass = std::isfinite(measured) && measured <= bound;
}

// A signed metric against min and/or max.
void judge_within(GateResult& r, Real measured, const Gate& g) {
  r.measured = measured;
  r.measured_text = std::isfinite(measured) ? number_text(measured, 5) : "not finite";
  r.pass = std::isfinite(measured) && (!g.min || measured >= *g.min) && (!g.max || measured <= *g.max);
}

// The signed metrics of a drift run (energy_rate, energy_change_mean,
// position_bias, phase_error).
void judge_signed(GateResult& r, const Gate& g, const DriftCase& c) {
  if (g.metric == GateMetric::energy_rate) {
    judge_within(r, c.fit.rate, g);
    r.detail += ", class " + std::string(to_string(c.fit.kind));
    if (c.theoretical_rate) r.detail += ", theory " + number_text(*c.theoretical_rate, 5);
    return;
  }
  if (c.samples.empty()) {
    r.measured_text = "no samples";
    return;
  }
  if (g.metric == GateMetric::energy_change_mean) {
    Real sum = 0;
    for (const auto& smp : c.samples) sum += smp.energy_change;
    judge_within(r, sum / static_cast<Real>(c.samples.size()), g);
    r.detail += ", mean of " + std::to_string(c.samples.size()) + " samples";
    return;
  }
  const DriftSample& last = c.samples.back();
  if (g.metric == GateMetric::position_bias) {
    judge_within(r, last.position_offset.dot(*g.direction), g);
  } else {
    judge_within(r, last.phase_error, g);
    r.detail += " (rad; > 0 leads)";
  }
  if (std::isnan(*r.measured)) r.measured_text = "not measured (no reference)";
}

GateResult Plan::evaluate(const Gate& g) const {
  GateResult r;
  r.gate = g;
  if (g.min && g.max) {
    r.bound_text = "[" + number_text(*g.min, 5) + ", " + number_text(*g.max, 5) + "]";
  } else if (g.max) {
    r.bound_text = "<= " + number_text(*g.max, 5);
  } else if (g.min) {
    r.bound_text = ">= " + number_text(*g.min, 5);
  } else {
    r.bound_text = "== " + g.expect;
  }

  switch (g.metric) {
    case GateMetric::order: {
      const auto& run = convergence_.at(convergence_key(g));
      r.seconds = run.seconds;
      const ConvergenceCase* c = find_case(run.result.cases, g.integrator);
      if (!c->reference_failure.empty()) {
        r.measured_text = "reference failed";
        r.detail = c->reference_failure;
        return r;
      }
      const OrderFit& fit = g.component == "velocity" ? c->fit_velocity : c->fit_position;
      if (!fit.ok) {
        r.measured_text = "no fit";
        r.detail = fit.why;
        return r;
      }
      r.measured = fit.order;
      r.measured_text = number_text(fit.order, 5);
      r.pass = fit.order >= *g.min && fit.order <= *g.max;
      r.detail = g.component + " error, " + std::to_string(c->points.size()) + " dt from " +
                 number_text(c->points.front().dt, 5) + " (" + fit.why + ")";
      return r;
    }
    case GateMetric::energy_error:
    case GateMetric::drift_class:
    case GateMetric::momentum_drift:
    case GateMetric::angular_momentum_drift:
    case GateMetric::position_error:
    case GateMetric::energy_rate:
    case GateMetric::energy_change_mean:
    case GateMetric::position_bias:
    case GateMetric::phase_error: {
      const auto& run = drift_.at(drift_key(g));
      r.seconds = run.seconds;
      const DriftCase* c = find_case(run.result.cases, g.integrator);
      r.detail = "dt " + number_text(c->dt, 5) + " to t = " + number_text(c->t_end, 5);
      const bool momentum = g.metric == GateMetric::momentum_drift || g.metric == GateMetric::angular_momentum_drift;
      if (c->diverged && momentum && c->reference_failure.empty()) {
        // A run stopped for its energy error (explicit Euler on an orbit)
        // still measured the momenta until then, and a scheme that
        // conserves them exactly must not fail a momentum gate for its energy.
        const Real drift =
            g.metric == GateMetric::momentum_drift ? c->max_momentum_drift : c->max_angular_momentum_drift;
        judge_at_most(r, drift, *g.max);
        r.detail += "; measured until the run diverged at t = " + number_text(c->diverged_at, 5);
        return r;
      }
      if (c->diverged) {
        r.measured_text = "diverged at t = " + number_text(c->diverged_at, 5);
        return r;
      }
      const bool against_reference = g.metric == GateMetric::position_error || g.metric == GateMetric::position_bias ||
                                     g.metric == GateMetric::phase_error;
      if (against_reference && !c->reference_failure.empty()) {
        r.measured_text = "reference failed";
        r.detail = c->reference_failure;
        return r;
      }
      if (g.metric == GateMetric::energy_rate || g.metric == GateMetric::energy_change_mean ||
          g.metric == GateMetric::position_bias || g.metric == GateMetric::phase_error) {
        judge_signed(r, g, *c);
      } else if (g.metric == GateMetric::energy_error) {
        judge_at_most(r, c->max_energy_error, *g.max);
        if (c->budget) r.detail += ", energy budget (dissipative)";
      } else if (g.metric == GateMetric::position_error) {
        judge_at_most(r, c->max_position_error, *g.max);
        if (std::isnan(c->max_position_error))
          r.measured_text = "not measured (the problem's drift_position_error is off)";
      } else if (g.metric == GateMetric::momentum_drift) {
        judge_at_most(r, c->max_momentum_drift, *g.max);
      } else if (g.metric == GateMetric::angular_momentum_drift) {
        judge_at_most(r, c->max_angular_momentum_drift, *g.max);
      } else {
        r.measured_text = to_string(c->fit.kind);
        r.pass = r.measured_text == g.expect;
        r.detail += ", envelope exponent " + number_text(c->fit.exponent, 5);
      }
      return r;
    }
    case GateMetric::stable_dt: {
      const auto& run = stability_.at(stability_key(g));
      r.seconds = run.seconds;
      const StabilityCase* c = find_case(run.result.cases, g.integrator);
      r.detail = "over " + number_text(c->span, 5) + " s";
      if (!c->largest_stable_dt) {
        r.measured_text = "none stable";
        return r;
      }
      r.measured = *c->largest_stable_dt;
      r.measured_text = number_text(*r.measured, 5);
      r.pass = *r.measured >= *g.min;
      if (c->theoretical_dt) r.detail += ", theory " + number_text(*c->theoretical_dt, 5);
      return r;
    }
    case GateMetric::reference_agreement: {
      const auto& run = references_.at(reference_key(g));
      r.seconds = run.seconds;
      const ReferenceCheck& c = run.result;
      if (!c.failure.empty()) {
        r.measured_text = "reference failed";
        r.detail = c.failure;
        return r;
      }
      judge_at_most(r, std::max(c.error_position, c.error_velocity), *g.max);
      r.detail = "against the " + c.against + ": position " + number_text(c.error_position, 5) + ", velocity " +
                 number_text(c.error_velocity, 5);
      return r;
    }
  }
  return r;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and return.
        out += static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r' ? '?' : c;
    }
  }
  return out;
}

}  // namespace

ConvergenceSettings convergence_settings(const Gate& g, const Problem& p) {
  ConvergenceSettings s;
  s.dt_max = g.dt_max ? *g.dt_max : p.run.dt_max * g.dt_max_scale.value_or(1);
  s.levels = g.levels.value_or(p.run.levels);
  s.t_end = p.run.t_end;
  if (g.span.t_end) s.t_end = *g.span.t_end;
  if (g.span.periods) s.t_end = p.t0 + *g.span.periods * p.scales.time;
  return s;
}

bool GateReport::all_pass() const { return failures() == 0; }

std::size_t GateReport::failures() const {
  std::size_t n = 0;
  for (const auto& r : results) n += r.pass ? 0 : 1;
  return n;
}

Table GateReport::table() const {
  Table t;
  t.name = "gates";
  t.title = "Accuracy gates";
  t.columns = {"gate", "problem", "subject", "precision", "metric", "measured", "bound", "verdict", "detail"};
  for (const auto& r : results) {
    const Gate& g = r.gate;
    t.rows.push_back({g.name, g.problem, g.integrator.empty() ? g.reference : g.integrator,
                      runs::precision_name(g.precision), to_string(g.metric), r.measured_text, r.bound_text,
                      r.pass ? "PASS" : "FAIL", r.detail});
  }
  t.notes.push_back(std::to_string(results.size() - failures()) + " of " + std::to_string(results.size()) +
                    " gates passed in " + number_text(seconds, 5) + " s.");
  return t;
}

std::string GateReport::junit_xml() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"odeval gates\" tests=\"" << results.size() << "\" failures=\"" << failures()
      << "\" time=\"" << seconds << "\">\n";
  out << "  <testsuite name=\"odeval.gates\" tests=\"" << results.size() << "\" failures=\"" << failures()
      << "\" errors=\"0\" time=\"" << seconds << "\">\n";
  for (const auto& r : results) {
    const Gate& g = r.gate;
    out << "    <testcase classname=\"odeval.gates." << xml_escaped(g.problem) << "\" name=\"" << xml_escaped(g.name)
        << "\" time=\"" << r.seconds << "\"";
    const std::string summary = to_string(g.metric) + std::string(": measured ") + r.measured_text + ", bound " +
                                r.bound_text + (r.detail.empty() ? "" : " (" + r.detail + ")");
    if (r.pass) {
      out << ">\n      <system-out>" << xml_escaped(summary) << "</system-out>\n    </testcase>\n";
    } else {
      out << ">\n      <failure message=\"" << xml_escaped(summary) << "\" type=\"gate\">"
          << xml_escaped(g.why.empty() ? summary : summary + "\n" + g.why) << "</failure>\n    </testcase>\n";
    }
  }
  out << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

GateReport run_gates(const GateFile& file, const GateEnvironment& env, const RunControl& control) {
  const auto start = Clock::now();
  check_gates(file, env);
  Plan plan(file, env);
  plan.run(control);
  GateReport report;
  for (const Gate& g : file.gates) report.results.push_back(plan.evaluate(g));
  report.seconds = seconds_since(start);
  return report;
}

}  // namespace odeval::gates

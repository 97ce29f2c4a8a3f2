#include "message_number.hpp"

#include <odeval/studies/drift.hpp>
#include <odeval/studies/fit.hpp>
#include <odeval/studies/interrupt.hpp>
#include <odeval/studies/metrics.hpp>
#include <odeval/studies/parallel.hpp>
#include <odeval/studies/progress.hpp>
#include <odeval/studies/reference_source.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

namespace odeval {

using detail::message_number;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
// An energy gain of half the energy scale means the motion is no longer the
// problem's (explicit Euler's Kepler orbit has spiralled out towards E = 0,
// where |E - E0| / |E0| saturates at 1 and would pass for "bounded").
constexpr Real kEnergyBlowUp = 0.5;

Real span_of(const Problem& p, const DriftSettings& s) {
  if (s.t_end) return *s.t_end - p.t0;
  if (s.periods) return *s.periods * p.scales.time;
  return p.run.drift_t_end - p.t0;
}

// Sample step indices: strictly increasing, even (so that Simpson's rule
// closes on every sample), and jittered by the golden-ratio sequence so that
// the sampling cannot alias with any period of the motion.
std::vector<std::int64_t> sample_steps(std::int64_t steps, int samples) {
  constexpr Real kGolden = 0.61803398874989485;
  std::vector<std::int64_t> out;
  const std::int64_t pairs = steps / 2;
  const int m = static_cast<int>(std::min<std::int64_t>(samples, pairs));
  for (int j = 0; j < m; ++j) {
    Real frac = (j + 1) * kGolden;
    frac -= std::floor(frac);
    const Real position = (j + (j + 1 == m ? 1.0 : frac)) / m;  // the last sample is the end of the run
    std::int64_t k = 2 * static_cast<std::int64_t>(std::llround(position * static_cast<Real>(pairs)));
    if (!out.empty() && k <= out.back()) k = out.back() + 2;
    if (k > 2 * pairs) break;
    if (k > 0) out.push_back(k);
  }
  return out;
}

// Least-squares line y = a + b x; returns (b, residual sum of squares).
std::pair<Real, Real> line_fit(const std::vector<Real>& x, const std::vector<Real>& y) {
  const auto n = static_cast<Real>(x.size());
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const Real b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const Real a = (sy - b * sx) / n;
  Real rss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) rss += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  return {b, rss};
}

}  // namespace

const char* to_string(DriftClass c) {
  switch (c) {
    case DriftClass::bounded:
      return "bounded";
    case DriftClass::secular:
      return "secular";
    case DriftClass::exponential:
      return "exponential";
    case DriftClass::diverged:
      return "diverged";
  }
  return "?";
}

// Energy errors below this (in energy scales) are rounding: the floor of the
// order fits too.
constexpr Real kRoundingLevel = 1e-11;

EnvelopeFit classify_envelope(const std::vector<Real>& t, const std::vector<Real>& error) {
  EnvelopeFit fit;
  constexpr int kWindows = 8;
  if (t.size() < 2 * kWindows) return fit;
  const Real t0 = 0, span = t.back();
  std::vector<Real> env(kWindows, 0), tw(kWindows, 0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const int w = std::min(kWindows - 1, static_cast<int>((t[i] - t0) / span * kWindows));
    if (error[i] >= env[w]) {
      env[w] = error[i];
    }
    tw[w] = t0 + span * (w + 1) / kWindows;  // window end
  }
  std::vector<Real> lt, le, tt;
  for (int w = 1; w < kWindows; ++w) {
    // A window whose envelope is exactly zero (roundoff-exact invariants) is
    // bounded by definition; floor it so the logs stay finite.
    const Real e = std::max(env[w], Real{1e-300});
    lt.push_back(std::log(tw[w]));
    le.push_back(std::log(e));
    tt.push_back(tw[w]);
  }
  const auto [p, rss_power] = line_fit(lt, le);
  const auto [r, rss_exp] = line_fit(tt, le);
  fit.exponent = p;
  fit.rate = r;
  // An error that never leaves the rounding level is a random walk of
  // rounding errors (growing as t^(1/2)), not the method's drift.
  const bool at_rounding = *std::max_element(env.begin(), env.end()) < kRoundingLevel;
  if (p < 0.3 || at_rounding) {
    fit.kind = DriftClass::bounded;
  } else if (rss_exp < rss_power && r * span > 3) {
    fit.kind = DriftClass::exponential;
  } else {
    fit.kind = DriftClass::secular;
  }
  return fit;
}

const char* energy_trend(const std::vector<DriftSample>& samples) {
  bool below = true, above = true, beyond_rounding = false;
  for (const auto& smp : samples) {
    // Within the rounding level the sign is noise.
    if (std::abs(smp.energy_change) < kRoundingLevel) continue;
    beyond_rounding = true;
    below = below && smp.energy_change < 0;
    above = above && smp.energy_change > 0;
  }
  if (!beyond_rounding) return "rounding";
  return below ? "loss" : above ? "gain" : "mixed";
}

namespace {

DriftCase run_case(const Problem& p, const IntegratorChoice& choice, Real dt, const DriftSettings& s,
                   const ProblemReference* ref, const std::stop_token& stop) {
  DriftCase c;
  c.problem = p.name;
  c.integrator = choice.name;
  c.dt = dt;
  const StepPlan plan = plan_steps(p.t0, p.t0 + span_of(p, s), dt);
  const std::int64_t steps = plan.steps;
  c.t_end = plan.end;
  c.t_end_miss = plan.miss;
  c.budget = !p.conserves_energy;
  const std::vector<std::int64_t> at = sample_steps(steps, s.samples);

  auto integrator = choice.make();
  State state = p.initial;
  const Real e0 = p.system.energy(state, p.t0);
  // Dissipated work by composite Simpson over pairs of steps: fourth order,
  // at least the order of every method measured.
  Real work = 0;
  Real power_a = c.budget ? p.system.dissipated_power(state, p.t0) : 0;
  Real power_b = 0;
  std::size_t next = 0;
  c.max_momentum_drift = p.conserves_momentum ? 0 : kNaN;
  c.max_angular_momentum_drift = p.conserves_angular_momentum ? 0 : kNaN;
  bool blown = false;
  const auto start = std::chrono::steady_clock::now();
  const IntegrationOutcome out = integrate_interruptibly(
      stop, p.system, *integrator, state, p.t0, dt, steps, [&](std::int64_t k, Real t, const State& st) {
        if (k == 0) return true;
        // Every step, not only at samples: a blow-up is reported at the step
        // it happens.
        if (excursion(p, st) > kBlowUpExcursion) {
          blown = true;
          return false;
        }
        if (c.budget) {
          const Real power = p.system.dissipated_power(st, t);
          if (k % 2 == 1) {
            power_b = power;
          } else {
            work += dt / 3 * (power_a + 4 * power_b + power);
            power_a = power;
          }
        }
        if (next >= at.size() || k != at[next]) return true;
        ++next;
        const Real e = p.system.energy(st, t);
        const Real change = (e + work - e0) / p.scales.energy;
        DriftSample smp{t, std::abs(change), kNaN, change};
        if (ref && ref->ok()) smp.position_error = position_error(st, ref->states[next - 1], p.scales);
        c.samples.push_back(smp);
        if (p.conserves_momentum) c.max_momentum_drift = std::max(c.max_momentum_drift, momentum_drift(p, st));
        if (p.conserves_angular_momentum) {
          c.max_angular_momentum_drift = std::max(c.max_angular_momentum_drift, angular_momentum_drift(p, st));
        }
        // Only a gain of energy is a blow-up: a method that damps (backward
        // Euler) loses at most E(0), and its error saturates there.
        if (!std::isfinite(smp.energy_error) || change > kEnergyBlowUp) {
          blown = true;
          return false;
        }
        return true;
      });
  c.wall_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  c.steps = out.steps;
  c.force_evaluations = integrator->force_evaluations();
  if (out.diverged || blown) {
    c.diverged = true;
    c.diverged_at = out.time;
    c.failure = out.failure;
    c.fit.kind = DriftClass::diverged;
    // The series stops at the last sample still in range: no infinities, no
    // saturated tail on the plots.
    if (!c.samples.empty() && !(c.samples.back().energy_error <= kEnergyBlowUp)) c.samples.pop_back();
  }
  for (const auto& smp : c.samples) {
    c.max_energy_error = std::max(c.max_energy_error, smp.energy_error);
    if (std::isfinite(smp.position_error)) c.max_position_error = std::max(c.max_position_error, smp.position_error);
  }
  if (!c.samples.empty()) c.final_energy_error = c.samples.back().energy_error;
  if (!ref || !ref->ok()) c.max_position_error = kNaN;
  if (ref && !ref->ok()) c.reference_failure = ref->failure;
  if (ref && ref->ok() && !c.diverged && std::isfinite(c.max_position_error)) {
    c.reference_error = ref->error.position;
    c.position_error_unresolved = !(c.max_position_error >= 100 * ref->error.position);
  }
  std::vector<Real> t, e;
  for (const auto& smp : c.samples) {
    t.push_back(smp.t - p.t0);
    e.push_back(smp.energy_error);
  }
  if (!c.diverged) {
    c.fit = classify_envelope(t, e);
  } else if (t.size() >= 16) {
    c.growth_before_divergence = classify_envelope(t, e);
  }
  return c;
}

}  // namespace

DriftResult run_drift(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                      const DriftSettings& settings, const RunControl& control) {
  struct Job {
    std::size_t problem, integrator;
    Real dt;
    std::int64_t index;
  };
  std::vector<Job> jobs;
  std::size_t index = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& p = problems[i];
    const Real span = span_of(p, settings);
    if (!std::isfinite(span) || span <= 0) throw std::invalid_argument("--periods/--t-end: expected a span > 0");
    const std::vector<Real> dts = settings.dts.empty() ? std::vector<Real>{p.run.drift_dt} : settings.dts;
    for (Real dt : dts) {
      if (!std::isfinite(dt) || dt <= 0)
        throw std::invalid_argument("--dt: expected a finite value > 0, got " + message_number(dt));
      if (dt > span)
        throw std::invalid_argument("--dt: " + message_number(dt) + " is longer than the span " + message_number(span));
      for (std::size_t j = 0; j < integrators.size(); ++j) {
        if (in_shard(control, index)) jobs.push_back({i, j, dt, static_cast<std::int64_t>(index)});
        ++index;
      }
    }
  }
  // One reference per (problem, dt): the sample times depend on dt.
  std::map<std::pair<std::size_t, Real>, ProblemReference> refs;
  const auto measured = [&](std::size_t problem) {
    return settings.position_error && problems[problem].run.drift_position_error;
  };
  std::vector<std::pair<std::size_t, Real>> keys;
  if (settings.position_error) {
    for (const auto& job : jobs) {
      if (measured(job.problem)) refs.try_emplace({job.problem, job.dt});
    }
    for (const auto& [key, value] : refs) keys.push_back(key);
  }
  const auto solve = [&](std::size_t n) {
    const auto [i, dt] = keys[n];
    const Problem& p = problems[i];
    const std::int64_t steps = plan_steps(p.t0, p.t0 + span_of(p, settings), dt).steps;
    std::vector<Real> times;
    for (std::int64_t k : sample_steps(steps, settings.samples)) times.push_back(p.t0 + static_cast<Real>(k) * dt);
    refs.at(keys[n]) = solve_reference(
        control, p, times,
        ReferenceRequest{.name = settings.reference, .measure_error = true, .tolerance = settings.reference_tolerance});
  };
  // A case waits for its own reference only (none where the problem's
  // position error is not measured); keys are sorted, as the map is.
  const auto reference_of = [&](std::size_t n) {
    const Job& job = jobs[n];
    if (!measured(job.problem)) return keys.size();
    const std::pair<std::size_t, Real> key{job.problem, job.dt};
    return static_cast<std::size_t>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
  };
  DriftResult result;
  result.cases.resize(jobs.size());
  Progress progress("drift", jobs.size(), control.progress);
  parallel_for_after(keys.size(), jobs.size(), control.jobs, control.stop, solve, reference_of, [&](std::size_t n) {
    const Job& job = jobs[n];
    const ProblemReference* ref = measured(job.problem) ? &refs.at({job.problem, job.dt}) : nullptr;
    result.cases[n] = run_case(problems[job.problem], integrators[job.integrator], job.dt, settings, ref, control.stop);
    result.cases[n].case_index = job.index;
    progress.advance();
  });
  for (auto& [key, ref] : refs) result.references.push_back(std::move(ref));
  return result;
}

namespace {

// A note on the runs whose dt does not divide their span: they end at
// t0 + n dt, off the requested end, and the note says by how much.
std::string end_misses(const std::vector<DriftCase>& cases) {
  std::string listed;
  int count = 0;
  for (const auto& c : cases) {
    if (c.t_end_miss == 0) continue;
    if (++count <= 5) {
      listed += std::string(count > 1 ? "; " : "") + c.problem + " at dt = " + message_number(c.dt) +
                " ends at t = " + message_number(c.t_end) + " (" + message_number(std::abs(c.t_end_miss)) +
                (c.t_end_miss > 0 ? " past" : " short of") + " t = " + message_number(c.t_end - c.t_end_miss) + ")";
    }
  }
  if (count == 0) return {};
  if (count > 5) listed += "; and " + std::to_string(count - 5) + " more";
  return "t_end is t0 + n dt, where the last step ends; dt does not divide the span of " + std::to_string(count) +
         (count == 1 ? " run: " : " runs: ") + listed + ".";
}

}  // namespace

bool DriftResult::complete() const {
  for (const auto& c : cases) {
    if (!c.reference_failure.empty()) return false;
  }
  return true;
}

Table DriftResult::summary_table() const {
  Table t;
  t.name = "drift";
  t.title = "Energy drift over long runs";
  t.columns = {"problem",
               "integrator",
               "dt",
               "t_end",
               "measure",
               "max_rel_energy_error",
               "final_rel_energy_error",
               "class",
               "growth_exponent",
               "growth_rate",
               "max_position_error",
               "max_momentum_drift",
               "max_angular_momentum_drift",
               "status",
               "wall_seconds",
               "energy_trend",
               "reference_error"};
  for (const auto& c : cases) {
    const bool d = c.diverged;
    std::string status = !c.failure.empty() ? c.failure : d ? "diverged at t = " + message_number(c.diverged_at) : "ok";
    if (const auto& g = c.growth_before_divergence) {
      status += std::string("; before it: ") + to_string(g->kind);
      if (g->kind == DriftClass::secular) status += " (t^" + message_number(g->exponent) + ")";
      if (g->kind == DriftClass::exponential) status += " (rate " + message_number(g->rate) + ")";
    }
    if (!c.reference_failure.empty()) status += "; reference failed: " + c.reference_failure;
    if (c.position_error_unresolved) {
      status += std::isfinite(c.reference_error)
                    ? "; position error within 100x the reference's error " + message_number(c.reference_error)
                    : "; position error unresolved: the reference's error is unknown";
    }
    add_row(t, c.case_index,
            {c.problem, c.integrator, c.dt, c.t_end, c.budget ? "budget |E+W-E0|/Es" : "|E-E0|/Es",
             d ? Cell{} : Cell{c.max_energy_error}, d ? Cell{} : Cell{c.final_energy_error}, to_string(c.fit.kind),
             d ? Cell{} : Cell{c.fit.exponent}, d ? Cell{} : Cell{c.fit.rate}, d ? Cell{} : Cell{c.max_position_error},
             d ? Cell{} : Cell{c.max_momentum_drift}, d ? Cell{} : Cell{c.max_angular_momentum_drift}, status,
             c.wall_seconds, d ? Cell{} : Cell{std::string(energy_trend(c.samples))},
             std::isfinite(c.reference_error) ? Cell{c.reference_error} : Cell{}});
  }
  t.notes.push_back(
      "class: bounded (envelope exponent < 0.3), secular (power law t^p, p = growth_exponent), "
      "exponential (exp(r t), r = growth_rate) or diverged; fitted on the maxima of 8 windows, the "
      "first left out.");
  t.notes.push_back(
      "max_position_error: against the problem's reference (the closed form, rkf78-long-double or gsl-rk8pd: "
      "docs/references.md), whose own position error over the run's samples is reference_error, measured; a "
      "position error within 100 times it is flagged in the status.");
  t.notes.push_back(
      "With damping or drag the energy budget |E(t) + W(t) - E(0)| / E_s is measured, W by Simpson's rule.");
  if (const std::string misses = end_misses(cases); !misses.empty()) t.notes.push_back(misses);
  t.notes.push_back(
      "energy_trend: loss (every sample below E(0): the method damps), gain, mixed, or rounding (never beyond "
      "1e-11 E_s).");
  return t;
}

Table DriftResult::series_table() const {
  Table t;
  t.name = "drift_series";
  t.title = "Energy and position error against time";
  t.columns = {"problem", "integrator", "dt", "t", "rel_energy_error", "position_error", "energy_change"};
  for (const auto& c : cases) {
    for (const auto& s : c.samples)
      add_row(t, c.case_index, {c.problem, c.integrator, c.dt, s.t, s.energy_error, s.position_error, s.energy_change});
  }
  return t;
}

}  // namespace odeval

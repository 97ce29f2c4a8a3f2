#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/xpbd.hpp>
#include <odeval/core/number_text.hpp>
#include <odeval/core/scalar_cast.hpp>

#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/fit.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <variant>

namespace odeval::runs {

using execution::in_shard;
using execution::integrate_interruptibly;
using execution::IntegratorChoice;
using execution::parallel_for_after;
using execution::Progress;
using execution::RunControl;
using output::add_row;
using output::Cell;
using output::Table;
using references::angular_momentum_drift;
using references::excursion;
using references::kBlowUpExcursion;
using references::momentum_drift;
using references::position_error;
using references::ProblemReference;
using references::ReferenceRequest;
using references::solve_reference;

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

// Least-squares line y = a + b x; returns (b, a, residual sum of squares).
std::tuple<Real, Real, Real> line_fit_with_intercept(const std::vector<Real>& x, const std::vector<Real>& y) {
  const auto n = static_cast<Real>(x.size());
  Real mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  Real sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const Real b = sxy / sxx;
  const Real a = my - b * mx;
  Real rss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) rss += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  return {b, a, rss};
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

Real rounding_sensitivity(const Problem& p, const State& s, Real t) {
  Matrix3X f(3, s.size());
  p.system.total_force(t, s.x(), s.v(), f);
  Real sum = 0;
  for (Index i = 0; i < s.size(); ++i) {
    if (p.system.pinned(i)) continue;
    sum += (s.x().col(i).cwiseProduct(f.col(i))).cwiseAbs().sum() + p.system.masses()[i] * s.v().col(i).squaredNorm();
  }
  return sum / p.scales.energy;
}

Real drift_rounding_level(Precision precision, std::int64_t steps, Real sensitivity) {
  // In double the fixed level stays, so that a double case's class and trend
  // do not depend on its G: the formula with double's u = 2^-53 is below it
  // on the catalog's drift runs but spring-pair (1.7e-11) and
  // spring-stiff-chain (up to 4.5e-10), where every sample's error is above
  // the formula's level too but implicit-midpoint's on the chain (docs/drift.md).
  if (precision == Precision::double_precision) return kDoubleRoundingLevel;
  // ulp(q) <= 2 u |q|: the walk's standard deviation is at most
  // u sqrt(n) G / sqrt(3), and 3 u sqrt(n) G is 5.2 of them, which the walk's
  // maximum over a run passes with probability below 1e-6.
  const Real u = precision_epsilon(precision) / 2;
  return std::max(kDoubleRoundingLevel, 3 * u * std::sqrt(static_cast<Real>(steps)) * sensitivity);
}
// The least |r| span of an exponential class: below it e^{r t} - 1 is within
// 14% of r t over the whole span, and the growth is better told as secular
// (rk4's geometric loss on the oscillator, |r| span ~ 3e-4 over 300 periods).
constexpr Real kExponentialSpan = 0.25;

EnvelopeFit classify_envelope(const std::vector<Real>& t, const std::vector<Real>& error,
                              const std::vector<Real>& log_ratio, Real e0, Real rounding_level) {
  EnvelopeFit fit;
  constexpr int kWindows = 8;
  if (t.size() < 2 * kWindows) return fit;
  const Real t0 = 0, span = t.back();
  const auto window_of = [&](Real ti) { return std::min(kWindows - 1, static_cast<int>((ti - t0) / span * kWindows)); };
  std::vector<Real> env(kWindows, 0), tw(kWindows, 0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const int w = window_of(t[i]);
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
  fit.exponent = p;
  // An error that never leaves the rounding level is a random walk of
  // rounding errors (growing as t^(1/2)), not the method's drift.
  if (*std::max_element(env.begin(), env.end()) < rounding_level) {
    fit.kind = DriftClass::bounded;
    return fit;
  }
  // The samples where log((E + W) / E0) is defined: all of them, or those
  // before the energy decayed to the rounding level.
  std::vector<Real> tr, yr;
  if (log_ratio.size() == t.size() && e0 > 0) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!std::isfinite(log_ratio[i])) continue;
      tr.push_back(t[i]);
      yr.push_back(log_ratio[i]);
    }
  }
  bool exponential = false;
  if (tr.size() >= 2 * kWindows) {
    // The geometric law E = E0 e^{a + r t}, fitted where it is linear: in
    // log(E / E0) against t.
    const auto [r, a, rss_line] = line_fit_with_intercept(tr, yr);
    static_cast<void>(rss_line);
    fit.rate = r;
    // Both laws' predictions of the error, sample by sample (in log, where
    // the error is above rounding): the power law's from its fit to the
    // envelope, the geometric law's e0 |e^{a + r t} - 1|. Sample by sample,
    // not on the envelope: a decay that is over within the first window
    // (backward Euler at h w = 0.1) leaves a flat envelope that any law fits.
    const auto [p_again, a_power, rss_envelope] = line_fit_with_intercept(lt, le);
    static_cast<void>(p_again);
    static_cast<void>(rss_envelope);
    Real rss_power_samples = 0, rss_geometric = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!(error[i] > rounding_level)) continue;
      const Real le_i = std::log(error[i]);
      const Real dp = le_i - (a_power + p * std::log(t[i]));
      const Real dg = le_i - std::log(std::max(e0 * std::abs(std::expm1(a + r * t[i])), Real{1e-300}));
      rss_power_samples += dp * dp;
      rss_geometric += dg * dg;
    }
    exponential = rss_geometric < rss_power_samples && std::abs(r) * tr.back() >= kExponentialSpan;
  } else {
    const auto [r, rss_exp] = line_fit(tt, le);
    fit.rate = r;
    exponential = rss_exp < rss_power && r * span > 3;
  }
  if (exponential) {
    fit.kind = DriftClass::exponential;
  } else if (p < 0.3) {
    fit.kind = DriftClass::bounded;
  } else {
    fit.kind = DriftClass::secular;
  }
  return fit;
}

Real oscillator_phase_error(const Problem& p, const State& s, const State& exact) {
  if (!p.closed_form) return kNaN;
  const auto* form = std::get_if<OscillatorMapping>(&*p.closed_form);
  if (!form || form->oscillator.c != 0) return kNaN;
  const Real w = std::sqrt(form->oscillator.k / form->oscillator.m);
  const auto phase = [&](const State& st) {
    const Index i = form->particle;
    const Real xi = (st.x().col(i) - form->equilibrium).dot(form->direction);
    const Real rate = st.v().col(i).dot(form->direction);
    return std::atan2(xi, rate / w);
  };
  const Real d = std::remainder(phase(s) - phase(exact), 2 * std::numbers::pi);
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

std::optional<Real> theoretical_energy_rate(const Problem& p, std::string_view integrator, Real h) {
  if (!p.closed_form || p.system.size() - p.system.pinned_count() != 1 || !p.conserves_energy) return std::nullopt;
  const auto* form = std::get_if<OscillatorMapping>(&*p.closed_form);
  if (!form || form->oscillator.c != 0) return std::nullopt;
  const Real x = h * std::sqrt(form->oscillator.k / form->oscillator.m);
  const Real x2 = x * x;
  if (integrator == "explicit-euler") return std::log1p(x2) / h;
  // Backward Euler, and its linearised forms: one Newton step is exact on
  // the linear force.
  if (integrator == "implicit-euler" || integrator == "implicit-euler-linear" ||
      integrator == "implicit-euler-linear-full")
    return -std::log1p(x2) / h;
  // xpbd on one spring: backward Euler in each of its s substeps (one sweep
  // solves a single linear constraint exactly), so g = (1 + (h w / s)^2)^-s.
  // (A name that only starts like it, a plugin's, is not the built-in.)
  if (integrator.rfind("xpbd", 0) == 0) {
    std::unique_ptr<Integrator> made;
    try {
      made = make_integrator(integrator);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    if (const auto* xpbd = dynamic_cast<const Xpbd*>(made.get())) {
      const Real s = xpbd->substeps();
      return -s * std::log1p(x2 / (s * s)) / h;
    }
  }
  if (integrator == "rk4") return std::log1p(-std::pow(x, 6) / 72 + std::pow(x, 8) / 576) / h;
  if (integrator == "symplectic-euler" || integrator == "symplectic-euler-x" || integrator == "velocity-verlet" ||
      integrator == "forest-ruth" || integrator == "implicit-midpoint")
    return Real{0};
  return std::nullopt;
}

std::optional<DriftClass> expected_drift_class(const Problem& p, const IntegratorTraits& integrator,
                                               std::optional<Real> rate, Real span) {
  if (!p.conserves_energy || p.system.velocity_dependent()) return std::nullopt;
  if (rate) {
    if (*rate == 0) return DriftClass::bounded;
    return std::abs(*rate) * span >= kExponentialSpan ? DriftClass::exponential : DriftClass::secular;
  }
  // Under a constant force alone the motion is unbounded and the
  // modified-energy argument below does not apply: the energy error is m g
  // times the position error, exact (rounding) for the methods of order 2
  // and more, which integrate the parabola exactly, and g h t / 2 (growing
  // as t) for the first-order ones, symplectic or not.
  const auto& forces = p.system.forces();
  const bool constant_force_only = !forces.empty() && std::all_of(forces.begin(), forces.end(), [](const auto& f) {
    return dynamic_cast<const BasicUniformGravity<Real>*>(f.get()) != nullptr;
  });
  if (constant_force_only) return integrator.order >= 2 ? DriftClass::bounded : DriftClass::secular;
  // A symplectic method conserves a modified energy, within O(h^p) of E,
  // while the motion stays bounded; a non-symplectic one of order p lets the
  // error grow as h^p t.
  if (integrator.symplectic) return DriftClass::bounded;
  if (integrator.name == "rk4") return DriftClass::secular;
  return std::nullopt;
}

const char* energy_trend(const std::vector<DriftSample>& samples, Real rounding_level) {
  bool below = true, above = true, beyond_rounding = false;
  for (const auto& smp : samples) {
    // Within the rounding level the sign is noise.
    if (std::abs(smp.energy_change) < rounding_level) continue;
    beyond_rounding = true;
    below = below && smp.energy_change < 0;
    above = above && smp.energy_change > 0;
  }
  if (!beyond_rounding) return "rounding";
  return below ? "loss" : above ? "gain" : "mixed";
}

namespace {

// The mass-weighted mean of x - x_exact over the free particles, in length
// scales.
Vec3 mean_offset(const Problem& p, const State& s, const State& exact) {
  Vec3 sum = Vec3::Zero();
  Real mass = 0;
  for (Index i = 0; i < s.size(); ++i) {
    if (p.system.pinned(i)) continue;
    const Real m = p.system.masses()[i];
    sum += m * (s.x().col(i) - exact.x().col(i));
    mass += m;
  }
  return mass > 0 ? Vec3(sum / (mass * p.scales.length)) : Vec3::Constant(kNaN);
}

// One run's samples, up to the end or a divergence.
struct SampledRun {
  std::vector<DriftSample> samples;
  IntegrationOutcome outcome;
  bool blown = false;
  const char* blown_by = "";        // what the blow-up was (the status says it)
  std::int64_t last_good_step = 0;  // the last step before the blow-up (all of them when none)
  Real max_momentum_drift = 0;
  Real max_angular_momentum_drift = 0;
  std::uint64_t force_evaluations = 0;
  LinearAlgebraWork linear_algebra;  // an implicit method's (integrator.hpp)
  Real wall_seconds = 0;
  Real rounding_sensitivity = 0;  // the largest over the initial state and the samples
};

// Runs `steps` steps of dt from the problem's initial state, in `system`'s
// scalar S, and samples the energy (budget-corrected) at the steps `at`,
// with the position error against `ref` (one state per sample) where given.
// Everything is measured in double: a float state is converted (exactly)
// at every step, and its energy evaluated with the problem's double system.
template <class S>
SampledRun sample_run(const Problem& p, const BasicParticleSystem<S>& system, BasicIntegrator<S>& integrator, Real dt,
                      std::int64_t steps, const std::vector<std::int64_t>& at, const ProblemReference* ref,
                      const std::stop_token& stop) {
  SampledRun run;
  const bool budget = !p.conserves_energy;
  BasicState<S> state = scalar_cast<S>(p.initial);
  const Real e0 = p.system.energy(p.initial, p.t0);
  // log((E + W) / E0) is defined where E0 is clear of the rounding level.
  const bool ratio = std::abs(e0) > kDoubleRoundingLevel * p.scales.energy;
  // Dissipated work by composite Simpson over pairs of steps: fourth order,
  // at least the order of every method measured.
  Real work = 0;
  Real power_a = budget ? p.system.dissipated_power(p.initial, p.t0) : 0;
  Real power_b = 0;
  std::size_t next = 0;
  run.max_momentum_drift = p.conserves_momentum ? 0 : kNaN;
  run.max_angular_momentum_drift = p.conserves_angular_momentum ? 0 : kNaN;
  State converted(p.initial.size());
  const auto in_double = [&](const BasicState<S>& st) -> const State& {
    if constexpr (std::is_same_v<S, Real>) {
      return st;
    } else {
      converted.data() = st.data().template cast<Real>();
      return converted;
    }
  };
  const auto start = std::chrono::steady_clock::now();
  run.outcome = integrate_interruptibly(
      stop, system, integrator, state, p.t0, dt, steps, [&](std::int64_t k, Real t, const BasicState<S>& raw) {
        const State& st = in_double(raw);
        if (k == 0) {
          run.rounding_sensitivity = rounding_sensitivity(p, st, t);
          return true;
        }
        // Every step, not only at samples: a blow-up is reported at the step
        // it happens.
        if (excursion(p, st) > kBlowUpExcursion) {
          run.blown = true;
          run.blown_by = "an excursion past 1000 scales";
          return false;
        }
        if (budget) {
          const Real power = p.system.dissipated_power(st, t);
          if (k % 2 == 1) {
            power_b = power;
          } else {
            work += dt / 3 * (power_a + 4 * power_b + power);
            power_a = power;
          }
        }
        if (next >= at.size() || k != at[next]) {
          run.last_good_step = k;
          return true;
        }
        ++next;
        const Real e = p.system.energy(st, t);
        const Real change = (e + work - e0) / p.scales.energy;
        // An energy decayed to the rounding level (backward Euler's, after
        // a few hundred periods) has no ratio left to take the log of.
        const Real quotient = (e + work) / e0;
        const bool resolved = ratio && quotient > 0 && std::abs(e + work) > kDoubleRoundingLevel * p.scales.energy;
        DriftSample smp{t, std::abs(change), kNaN, change, resolved ? std::log(quotient) : kNaN};
        if (ref && ref->ok()) {
          const State& exact = ref->states[next - 1];
          smp.position_error = position_error(st, exact, p.scales);
          smp.position_offset = mean_offset(p, st, exact);
          smp.phase_error = oscillator_phase_error(p, st, exact);
        }
        // Only a gain of energy is a blow-up: a method that damps (backward
        // Euler) loses at most E(0), and its error saturates there.
        if (!std::isfinite(smp.energy_error) || change > kEnergyBlowUp) {
          run.blown = true;
          // A gain with every position in range (xpbd's unconverged sweeps
          // on a stiff cloth store energy in stretched springs) is said so.
          run.blown_by = std::isfinite(smp.energy_error)
                             ? "an energy gain past half the energy scale, positions in range"
                             : "an energy that is not finite";
          // The series stops at the last sample still in range: no
          // infinities, no saturated tail on the plots.
          return false;
        }
        run.samples.push_back(smp);
        run.rounding_sensitivity = std::max(run.rounding_sensitivity, rounding_sensitivity(p, st, t));
        run.last_good_step = k;
        if (p.conserves_momentum) run.max_momentum_drift = std::max(run.max_momentum_drift, momentum_drift(p, st));
        if (p.conserves_angular_momentum) {
          run.max_angular_momentum_drift = std::max(run.max_angular_momentum_drift, angular_momentum_drift(p, st));
        }
        return true;
      });
  run.wall_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  run.force_evaluations = integrator.force_evaluations();
  run.linear_algebra = integrator.linear_algebra();
  return run;
}

// The run of sample_run in `precision`: a float run's system rounded to
// float once, its integrator the choice's float form.
SampledRun sample_run(const Problem& p, const IntegratorChoice& choice, Precision precision, Real dt,
                      std::int64_t steps, const std::vector<std::int64_t>& at, const ProblemReference* ref,
                      const std::stop_token& stop) {
  if (precision == Precision::float_precision) {
    const BasicParticleSystem<float> system = scalar_cast<float>(p.system);
    auto integrator = choice.make_float();
    return sample_run<float>(p, system, *integrator, dt, steps, at, ref, stop);
  }
  auto integrator = choice.make();
  return sample_run<Real>(p, p.system, *integrator, dt, steps, at, ref, stop);
}

// The level a run's samples are judged at, and log((E + W) / E0) left out
// where E0 or E + W is within it (as the run left it out at the double
// level, which a float level is never below).
Real judge_at_level(const Problem& p, Precision precision, std::int64_t steps, Real sensitivity,
                    std::vector<DriftSample>& samples) {
  const Real level = drift_rounding_level(precision, steps, sensitivity);
  if (precision == Precision::double_precision) return level;
  const Real e0 = p.system.energy(p.initial, p.t0) / p.scales.energy;
  for (auto& smp : samples) {
    if (!(std::abs(e0) > level && std::abs(e0 + smp.energy_change) > level)) smp.log_energy_ratio = kNaN;
  }
  return level;
}

EnvelopeFit classify_samples(const Problem& p, const std::vector<DriftSample>& samples, Real rounding_level) {
  std::vector<Real> t, e, y;
  for (const auto& smp : samples) {
    t.push_back(smp.t - p.t0);
    e.push_back(smp.energy_error);
    y.push_back(smp.log_energy_ratio);
  }
  const Real e0 = std::abs(p.system.energy(p.initial, p.t0)) / p.scales.energy;
  return classify_envelope(t, e, y, e0, rounding_level);
}

DriftCase run_case(const Problem& p, const IntegratorChoice& choice, Precision precision, Real dt,
                   const DriftSettings& s, const ProblemReference* ref, const std::stop_token& stop) {
  DriftCase c;
  c.problem = p.name;
  c.integrator = choice.name;
  c.precision = precision;
  c.dt = dt;
  const StepPlan plan = plan_steps(p.t0, p.t0 + span_of(p, s), dt);
  c.t_end = plan.end;
  c.t_end_miss = plan.miss;
  c.budget = !p.conserves_energy;
  c.theoretical_rate = theoretical_energy_rate(p, choice.name, dt);
  c.expected_class = expected_drift_class(p, choice.make()->traits(), c.theoretical_rate, plan.end - p.t0);
  SampledRun run = sample_run(p, choice, precision, dt, plan.steps, sample_steps(plan.steps, s.samples), ref, stop);
  c.samples = std::move(run.samples);
  c.rounding_sensitivity = run.rounding_sensitivity;
  c.rounding_level = judge_at_level(p, precision, run.outcome.steps, c.rounding_sensitivity, c.samples);
  c.max_momentum_drift = run.max_momentum_drift;
  c.max_angular_momentum_drift = run.max_angular_momentum_drift;
  c.wall_seconds = run.wall_seconds;
  c.steps = run.outcome.steps;
  c.force_evaluations = run.force_evaluations;
  c.linear_algebra = run.linear_algebra;
  if (run.outcome.diverged || run.blown) {
    c.diverged = true;
    c.diverged_at = run.outcome.time;
    c.diverged_by = run.blown ? run.blown_by : "a state that is not finite";
    c.failure = run.outcome.failure;
    c.fit.kind = DriftClass::diverged;
    // The run's own samples are spread over the whole span and few of them
    // fall before an early divergence (explicit Euler on the spring at
    // dt = 0.1 doubles its energy within 7 of its 1885 time units): the
    // steps before it are run again, sampled as densely as a whole run.
    // The same steps from the same state: the same states, bit for bit.
    if (run.last_good_step >= 32) {
      SampledRun before = sample_run(p, choice, precision, dt, run.last_good_step,
                                     sample_steps(run.last_good_step, s.samples), nullptr, stop);
      c.wall_seconds += before.wall_seconds;
      const Real level =
          judge_at_level(p, precision, before.outcome.steps, before.rounding_sensitivity, before.samples);
      // A growth that was still bounded on the steps before the divergence
      // (explicit Euler's eccentric orbit: a few jumps at pericentre) says
      // only that those steps were too few to show its law: not reported.
      if (before.samples.size() >= 16) {
        const EnvelopeFit growth = classify_samples(p, before.samples, level);
        if (growth.kind != DriftClass::bounded) c.growth_before_divergence = growth;
      }
    }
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
  if (!c.diverged) c.fit = classify_samples(p, c.samples, c.rounding_level);
  return c;
}

}  // namespace

DriftResult run_drift(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                      const DriftSettings& settings, const RunControl& control) {
  struct Job {
    std::size_t problem, integrator, precision;
    Real dt;
    std::int64_t index;
  };
  const std::vector<Precision>& precisions = settings.precisions;
  require_precisions(precisions, problems, integrators, settings.float_subset);
  std::vector<std::vector<Real>> dts_of;
  std::size_t per_precision = 0;
  for (const Problem& p : problems) {
    const Real span = span_of(p, settings);
    if (!std::isfinite(span) || span <= 0) throw std::invalid_argument("--periods/--t-end: expected a span > 0");
    const std::vector<Real> dts = settings.dts.empty() ? std::vector<Real>{p.run.drift_dt} : settings.dts;
    for (Real dt : dts) {
      if (!std::isfinite(dt) || dt <= 0)
        throw std::invalid_argument("--dt: expected a finite value > 0, got " + number_text(dt, 6));
      if (dt > span)
        throw std::invalid_argument("--dt: " + number_text(dt, 6) + " is longer than the span " + number_text(span, 6));
    }
    dts_of.push_back(dts);
    per_precision += dts.size() * integrators.size();
  }
  // The precision outermost: a double case keeps the index it has in a run
  // of double alone, and the float cases follow.
  std::vector<Job> jobs;
  for (std::size_t k = 0; k < precisions.size(); ++k) {
    std::size_t index = k * per_precision;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      for (Real dt : dts_of[i]) {
        for (std::size_t j = 0; j < integrators.size(); ++j, ++index) {
          if (!runs_in(precisions[k], settings.float_subset, problems[i].name, integrators[j].name)) continue;
          if (in_shard(control, index)) jobs.push_back({i, j, k, dt, static_cast<std::int64_t>(index)});
        }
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
    result.cases[n] = run_case(problems[job.problem], integrators[job.integrator], precisions[job.precision], job.dt,
                               settings, ref, control.stop);
    result.cases[n].case_index = job.index;
    progress.advance();
  });
  for (auto& [key, ref] : refs) result.references.push_back(std::move(ref));
  return result;
}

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
               "precision",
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
               "reference_error",
               "theoretical_rate",
               "status_code",
               "expected_class"};
  for (const auto& c : cases) {
    const bool d = c.diverged;
    std::string status = !c.failure.empty() ? c.failure
                         : d ? "diverged at t = " + number_text(c.diverged_at, 6) + " (" + c.diverged_by + ")"
                             : "ok";
    if (const auto& g = c.growth_before_divergence) {
      status += std::string("; ") + to_string(g->kind);
      if (g->kind == DriftClass::secular) status += " (t^" + number_text(g->exponent, 6) + ")";
      if (g->kind == DriftClass::exponential) status += " at rate " + number_text(g->rate, 6);
      if (g->kind == DriftClass::exponential && c.theoretical_rate)
        status += " (theory " + number_text(*c.theoretical_rate, 6) + ")";
      status += " before it";
    }
    if (!c.reference_failure.empty()) status += "; reference failed: " + c.reference_failure;
    if (c.position_error_unresolved) {
      status += std::isfinite(c.reference_error)
                    ? "; position error within 100x the reference's error " + number_text(c.reference_error, 6)
                    : "; position error unresolved: the reference's error is unknown";
    }
    add_row(t, c.case_index,
            {c.problem,
             c.integrator,
             precision_name(c.precision),
             c.dt,
             c.t_end,
             c.budget ? "budget |E+W-E0|/Es" : "|E-E0|/Es",
             d ? Cell{} : Cell{c.max_energy_error},
             d ? Cell{} : Cell{c.final_energy_error},
             to_string(c.fit.kind),
             d ? Cell{} : Cell{c.fit.exponent},
             d ? Cell{} : Cell{c.fit.rate},
             d ? Cell{} : Cell{c.max_position_error},
             d ? Cell{} : Cell{c.max_momentum_drift},
             d ? Cell{} : Cell{c.max_angular_momentum_drift},
             status,
             c.wall_seconds,
             d ? Cell{} : Cell{std::string(energy_trend(c.samples, c.rounding_level))},
             std::isfinite(c.reference_error) ? Cell{c.reference_error} : Cell{},
             c.theoretical_rate ? Cell{*c.theoretical_rate} : Cell{},
             std::string(!c.failure.empty() ? "failed"
                         : d                ? "diverged"
                                            : "ok"),
             c.expected_class ? Cell{std::string(to_string(*c.expected_class))} : Cell{}});
  }
  t.notes.push_back(
      "class: bounded (envelope exponent < 0.3, or the error at the rounding level 1e-11 E_s), secular (power law "
      "t^p, p = growth_exponent) or exponential (E + W = E0 e^{r t}: r = growth_rate, the slope of log((E + W) / "
      "E0) against t; exponential when that law predicts the error's envelope better than the power law and "
      "|r| span >= 0.25), or diverged (the status then says how the error grew before it); the envelope is the "
      "maxima of 8 windows, the first left out of the power law.");
  t.notes.push_back(
      "theoretical_rate: ln g(h w) / h where the one-step map multiplies the oscillator's energy by a fixed factor "
      "g (explicit Euler 1 + (h w)^2, rk4 1 - (h w)^6 / 72 + (h w)^8 / 576, backward Euler 1 / (1 + (h w)^2)), 0 "
      "for the symplectic methods; empty where unknown. rk4's loss is geometric too, but |r| span is far below "
      "0.25: secular.");
  t.notes.push_back(
      "max_position_error: against the problem's reference (the closed form, rkf78-long-double or gsl-rk8pd: "
      "docs/references.md), whose own position error over the run's samples is reference_error, measured; a "
      "position error within 100 times it is flagged in the status.");
  t.notes.push_back(
      "With damping or drag the energy budget |E(t) + W(t) - E(0)| / E_s is measured, W by Simpson's rule.");
  // One note for every table, whatever its cases: a note that counted the
  // runs would differ between a sweep's shards and its whole run.
  t.notes.push_back(
      "t_end is t0 + n dt, where the last step ends: where dt does not divide the span, past or short of the "
      "requested end by less than dt.");
  t.notes.push_back(
      "energy_trend: loss (every sample below E(0): the method damps), gain, mixed, or rounding (never beyond "
      "1e-11 E_s).");
  t.notes.push_back(
      "status_code: the status's first part: ok, diverged (a non-finite state, a blow-up or an energy gain past "
      "half the scale), failed (a step failed: an implicit method's Newton iteration). expected_class: the class "
      "theory expects (docs/studies.md): where theoretical_rate is known, bounded for 0, else exponential when |rate| "
      "span >= 0.25 (explicit Euler's growth, backward Euler's decay), secular below it (rk4); elsewhere on "
      "conservative problems bounded for the symplectic methods and secular for rk4; empty where theory says "
      "nothing (with damping, drag or a drive the budget E + W is measured, of which it does not speak).");
  if (std::any_of(cases.begin(), cases.end(),
                  [](const DriftCase& c) { return c.precision == Precision::float_precision; })) {
    t.notes.push_back(
        "precision float: the problem's system and initial state rounded to float, stepped in float, the energy and "
        "positions taken in double from the converted state against the same double references (docs/precision.md). "
        "Its rounding level, for the class and the energy trend, is 3 u sqrt(n) G E_s (u = 2^-24, n the steps, G the "
        "largest sum over the free particles' coordinates of |x f| + m v^2, over E_s, at the initial state and the "
        "samples): over 5 standard deviations of the energy's rounding walk (docs/drift.md).");
  }
  return t;
}

Table DriftResult::series_table() const {
  Table t;
  t.name = "drift_series";
  t.title = "Energy and position error against time";
  t.columns = {"problem", "integrator", "precision", "dt", "t", "rel_energy_error", "position_error", "energy_change"};
  for (const auto& c : cases) {
    for (const auto& s : c.samples)
      add_row(t, c.case_index,
              {c.problem, c.integrator, precision_name(c.precision), c.dt, s.t, s.energy_error, s.position_error,
               s.energy_change});
  }
  return t;
}

}  // namespace odeval::runs

#include <odeval/core/number_text.hpp>

#include <odeval/core/scalar_cast.hpp>
#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/runs/linear_step_map.hpp>
#include <odeval/runs/stability.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <type_traits>

namespace odeval::runs {

using execution::integrate_interruptibly;
using execution::IntegratorChoice;
using execution::parallel_for;
using execution::Progress;
using execution::RunControl;
using execution::throw_if_interrupted;
using output::add_row;
using output::Cell;
using output::Table;
using references::excursion;

namespace {

// The one-step map of velocity Verlet on xi'' = -xi with step tau, as (xi, v)
// -> M (xi, v); the composition is stable while |trace| <= 2 (det = 1).
Mat3 verlet_map(Real tau) {
  Mat3 m = Mat3::Identity();
  m(0, 0) = 1 - tau * tau / 2;
  m(0, 1) = tau;
  m(1, 0) = -tau * (1 - tau * tau / 4);
  m(1, 1) = 1 - tau * tau / 2;
  return m;
}

// The first h w where the Forest-Ruth composition's map leaves |trace| <= 2,
// by a scan then bisection (its substeps alone would give 2 (2 - 2^{1/3}) =
// 1.48, but the product stays stable a little beyond).
Real forest_ruth_limit() {
  const Real c = std::cbrt(2.0), w1 = 1 / (2 - c), w0 = -c / (2 - c);
  auto unstable = [&](Real h) {
    const Mat3 m = verlet_map(w1 * h) * verlet_map(w0 * h) * verlet_map(w1 * h);
    return std::abs(m(0, 0) + m(1, 1)) > 2;
  };
  Real lo = 0.01;
  while (!unstable(lo + 0.01)) lo += 0.01;
  Real hi = lo + 0.01;
  for (int i = 0; i < 60; ++i) {
    const Real mid = (lo + hi) / 2;
    (unstable(mid) ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace

std::optional<Real> oscillator_stability_limit(const std::string& integrator) {
  // |eigenvalues of the one-step map| <= 1 on xi'' = -w^2 xi, as h w grows:
  if (integrator == "symplectic-euler" || integrator == "symplectic-euler-x" || integrator == "velocity-verlet") {
    return 2.0;
  }
  if (integrator == "rk4") return 2 * std::sqrt(2.0);
  if (integrator == "forest-ruth") return forest_ruth_limit();
  return std::nullopt;
}

namespace {

// A run in scalar S: stable while every state, in double, stays within
// `factor` of the initial scale (stability.hpp), and finite.
template <class S>
bool stable_in(const Problem& p, const BasicParticleSystem<S>& system, BasicIntegrator<S>& integrator, Real dt,
               Real span, Real factor, const std::stop_token& stop) {
  const auto steps = static_cast<std::int64_t>(std::ceil(span / dt));
  bool ok = true;
  if constexpr (std::is_same_v<S, Real>) {
    State s = p.initial;
    const auto out =
        integrate_interruptibly(stop, system, integrator, s, p.t0, dt, steps, [&](std::int64_t, Real, const State& st) {
          if (excursion(p, st) > factor) ok = false;
          return ok;
        });
    return ok && !out.diverged;
  } else {
    BasicState<S> s = scalar_cast<S>(p.initial);
    State here(p.initial.size());
    const auto out = integrate_interruptibly(stop, system, integrator, s, p.t0, dt, steps,
                                             [&](std::int64_t, Real, const BasicState<S>& st) {
                                               here.data() = st.data().template cast<Real>();
                                               if (excursion(p, here) > factor) ok = false;
                                               return ok;
                                             });
    return ok && !out.diverged;
  }
}

std::unique_ptr<BasicIntegrator<float>> make_float(const IntegratorChoice& choice) {
  if (!choice.make_float) {
    throw std::invalid_argument("--precision float: " + choice.name +
                                " has no float form (only the explicit methods and xpbd exist in float)");
  }
  return choice.make_float();
}

}  // namespace

bool stable_at(const Problem& p, const IntegratorChoice& choice, Real dt, Real span, Real factor,
               const std::stop_token& stop, Precision precision) {
  if (precision == Precision::float_precision) {
    auto integrator = make_float(choice);
    return stable_in<float>(p, scalar_cast<float>(p.system), *integrator, dt, span, factor, stop);
  }
  auto integrator = choice.make();
  return stable_in<Real>(p, p.system, *integrator, dt, span, factor, stop);
}

namespace {

bool is_implicit(const std::string& integrator) { return integrator.rfind("implicit-", 0) == 0; }

// Half-width of the bracket about a theoretical limit, relative.
constexpr Real kTheoryBracket = 0.02;

// The largest frequency of a stiff problem, computed once per problem (a
// dense eigen-solve, or Lanczos for large networks).
std::optional<Real> computed_frequency(const Problem& p) {
  if (p.stiffness != Stiffness::stiff) return std::nullopt;
  return largest_frequency(p.system, p.initial, p.t0);
}

// The theoretical limit and its note.
void set_theory(StabilityCase& c, const Problem& p, const IntegratorChoice& choice, std::optional<Real> computed_w) {
  const std::string& integrator = choice.name;
  const auto limit = oscillator_stability_limit(integrator);
  if (is_implicit(integrator)) {
    // A-stability is a statement about linear oscillations: where the
    // problem has no frequency (orbits, free fall) the measured limit is a
    // nonlinear one (backward Euler's orbit decays onto the centre).
    c.theory_note = computed_w || p.max_frequency
                        ? "unconditionally stable (A-stable)"
                        : "A-stable: no step limit on linear oscillations (this problem states no frequency)";
  } else if (is_spring_problem(p) && choice.make()->traits().projects_springs) {
    // Its prediction alone is symplectic Euler's, limit 2 / w_max; the
    // projection is what removes the limit (docs/xpbd.md, its one-step map).
    c.theory_note =
        "no step limit on linear spring chains: converged, the substep is backward Euler's (A-stable); with "
        "finite sweeps the chain's one-step map was found stable at every h (xpbd.md)";
  } else if (computed_w && limit) {
    c.theoretical_dt = *limit / *computed_w;
    c.theory_note = "computed: " + number_text(*limit, 6) +
                    " / w_max, w_max = sqrt(lambda_max(M^-1 K)) = " + number_text(*computed_w, 6) + " at t0" +
                    (p.conserves_energy ? "" : " (undamped limit)");
  } else if ((computed_w || p.max_frequency) && p.conserves_energy && integrator == "explicit-euler") {
    c.theory_note = "none: unstable for every h > 0 (the finite-span value shrinks as the span grows)";
  } else if (p.max_frequency && p.conserves_energy && limit) {
    c.theoretical_dt = *limit / *p.max_frequency;
  } else if (limit) {
    c.theory_note = "no linear limit stated (damped or nonlinear problem)";
  }
}

// The linear limit on the map: the first h of the grid up from `floor` whose
// spectral radius exceeds 1, its edge bisected.
LinearLimit linear_limit_of(LinearStepMap& map, Real floor, Real ceiling, Real ratio, const std::stop_token& stop) {
  auto unstable = [&](Real h) {
    throw_if_interrupted(stop);
    return !(map.spectral_radius(h) <= 1 + kSpectralTolerance);
  };
  LinearLimit out;
  if (unstable(floor)) {
    out.unstable_everywhere = true;
    return out;
  }
  for (Real lo = floor, hi = floor * ratio; lo < ceiling; lo = hi, hi *= ratio) {
    if (!unstable(hi)) continue;
    while (hi - lo > Real{1e-6} * lo) {
      const Real mid = (lo + hi) / 2;
      (unstable(mid) ? hi : lo) = mid;
    }
    out.dt = lo;
    return out;
  }
  return out;
}

// Checks every dt below the bisected `top` (run_stability's step 2,
// stability.hpp): sets the contiguous limit, the islands above it and the
// resolution.
template <class Stable>
void contiguous_limit(StabilityCase& c, Real top, Real floor, const StabilitySettings& s, LinearStepMap* map,
                      Stable&& stable, const std::stop_token& stop) {
  const Real r = s.grid_ratio;
  std::vector<Real> grid;  // descending
  std::vector<bool> unstable;
  // The growth of the small motions over the span, rho^steps, flags a dt
  // past the bound; a run decides. (Near a gap's edges the two measures
  // differ by the constant between the map's eigenvector norm and the
  // excursion; the run at the lowest flag and below it settle the edge.)
  const auto flagged = [&](Real g) {
    throw_if_interrupted(stop);
    return !(std::ceil(c.span / g) * std::log(map->spectral_radius(g)) <= std::log(s.factor));
  };
  if (map && map->dense()) {
    for (Real g = top / r; g >= floor; g /= r) {
      grid.push_back(g);
      unstable.push_back(flagged(g));
    }
    c.resolution = "1% down to " + number_text(floor, 6) + " (linear map; runs where it grows)";
  } else {
    const Real bottom = std::max(floor, std::ldexp(top, -s.halvings));
    for (Real g = top / r; g > top / 2 && g >= floor; g /= r) grid.push_back(g);
    for (Real g = top / 2; g >= bottom; g /= 2) grid.push_back(g);
    for (const Real g : grid) unstable.push_back(map ? flagged(g) : !stable(g));
    c.resolution = "1% on [h/2, h], factors of 2 down to " + number_text(bottom, 6) +
                   (map ? " (linear map's growth by power iteration; runs where it grows)" : " (runs)");
  }
  // The lowest instability a run confirms (the map's flags are checked
  // from the bottom up until one holds).
  std::optional<std::size_t> u;
  for (std::size_t k = grid.size(); k-- > 0;) {
    if (!unstable[k]) continue;
    if (map && stable(grid[k])) {
      unstable[k] = false;
      continue;
    }
    u = k;
    break;
  }
  if (!u) {
    c.largest_stable_dt = top;
    return;
  }
  // A stable dt below it (a run confirms the map's word), then the edge.
  std::size_t j = *u + 1;
  while (j < grid.size() && map && !stable(grid[j])) ++j;
  for (std::size_t k = *u; k < j; ++k) unstable[k] = true;
  if (j < grid.size()) {
    Real lo = grid[j], hi = grid[j - 1];
    while (hi - lo > s.relative_tolerance * lo) {
      const Real mid = (lo + hi) / 2;
      (stable(mid) ? lo : hi) = mid;
    }
    c.largest_stable_dt = lo;
  }
  // The stable stretches above it, ascending; the topmost ends at `top`.
  std::optional<Real> low;
  for (std::size_t k = *u; k-- > 0;) {
    if (!unstable[k] && !low) low = grid[k];
    if (unstable[k] && low) {
      c.islands.push_back({*low, grid[k + 1]});
      low.reset();
    }
  }
  c.islands.push_back({low ? *low : top, top});
}

StabilityCase run_case(const Problem& p, const IntegratorChoice& choice, const StabilitySettings& s,
                       std::optional<Real> computed_w, Precision precision, const std::stop_token& stop) {
  StabilityCase c;
  c.problem = p.name;
  c.integrator = choice.name;
  c.precision = precision;
  c.span = s.periods ? *s.periods * p.scales.time : p.run.drift_t_end - p.t0;
  const Real T = p.scales.time;
  // A float case's system is rounded to float once, for all its runs.
  std::optional<BasicParticleSystem<float>> float_system;
  if (precision == Precision::float_precision) float_system = scalar_cast<float>(p.system);
  auto stable = [&](Real dt) {
    ++c.runs;
    if (float_system) {
      auto integrator = make_float(choice);
      return stable_in<float>(p, *float_system, *integrator, dt, c.span, s.factor, stop);
    }
    return stable_at(p, choice, dt, c.span, s.factor, stop);
  };
  const bool stiff = p.stiffness == Stiffness::stiff;
  if (stiff && is_implicit(choice.name) && !s.bisect_implicit_on_stiff) {
    c.bisected = false;
    set_theory(c, p, choice, computed_w);
    if (kFrameTime <= c.span) c.stable_at_frame_time = stable(kFrameTime);
    return c;
  }
  // A stiff problem's explicit limits, ~2 / w_max, may lie below dt_floor
  // time scales: the floor comes down to h w_max = 0.25.
  Real floor = s.dt_floor * T;
  if (const auto w = computed_w ? computed_w : p.max_frequency) floor = std::min(floor, Real{0.25} / *w);
  set_theory(c, p, choice, computed_w);
  // Bracket: halve until stable (or the floor), double until unstable. Where
  // theory gives a limit the bracket starts as its +-2%, which the runs
  // confirm or widen: the bisection then needs 6 runs near the limit, the
  // costliest ones, instead of 10 from a factor-2 bracket. The result is
  // still the measured limit; only the starting guess comes from theory.
  const Real start = c.theoretical_dt ? (1 - kTheoryBracket) * *c.theoretical_dt : T / 10;
  const Real up = c.theoretical_dt ? (1 + kTheoryBracket) / (1 - kTheoryBracket) : 2;
  Real lo = 0, hi = 0, dt = start;
  if (stable(dt)) {
    lo = dt;
    // Up to the span: a dt stable there ends the search without an
    // instability (an A-stable method on a spring).
    for (hi = up * dt; stable(hi); hi *= 2) {
      if (hi >= c.span) {
        c.search_end_stable = true;
        break;
      }
      lo = hi;
    }
  } else {
    hi = dt;
    for (dt = hi / 2; dt >= floor; dt /= 2) {
      if (stable(dt)) {
        lo = dt;
        break;
      }
      hi = dt;
    }
  }
  if (lo > 0 && hi > lo) {
    while (hi - lo > s.relative_tolerance * lo) {
      const Real mid = (lo + hi) / 2;
      (stable(mid) ? lo : hi) = mid;
    }
  }
  // The one-step map of the linearisation, where there is one: the linear
  // limit, and the check of every dt below the bisection's.
  std::optional<LinearStepMap> map;
  if (s.use_linear_map) map = LinearStepMap::make(p, choice, std::min(T / 10, c.span));
  if (map && map->dense() && !is_implicit(choice.name)) {
    const LinearLimit linear = linear_limit_of(*map, floor, c.span, s.grid_ratio, stop);
    c.linear_dt = linear.dt;
    c.linear_unstable = linear.unstable_everywhere;
    if (!c.theoretical_dt && c.linear_dt) {
      c.theoretical_dt = c.linear_dt;
      c.theory_note = "linear: the spectral radius of the one-step map of the linearisation at t0 reaches 1";
    } else if (!c.theoretical_dt && !linear.unstable_everywhere) {
      c.theory_note = "linear: the one-step map of the linearisation at t0 is stable up to the span";
    }
  }
  if (lo > 0) {
    c.bisected_dt = lo;
    // Where no h is stable in theory the finite span's figure is only a
    // note: not worth checking below.
    if (c.linear_unstable) {
      c.largest_stable_dt = lo;
    } else {
      contiguous_limit(c, lo, floor, s, map ? &*map : nullptr, stable, stop);
    }
  }
  // No stable h at all in theory (explicit Euler without damping): what the
  // finite span allowed is a note, not a limit.
  const bool none_in_theory = map ? c.linear_unstable : c.theory_note.rfind("none:", 0) == 0;
  if (none_in_theory && c.largest_stable_dt) {
    c.finite_span_dt = c.largest_stable_dt;
    c.largest_stable_dt.reset();
    c.theory_note = std::string(map ? "none: the one-step map's spectral radius exceeds 1 at every h down to " +
                                          number_text(floor, 6)
                                    : "none: unstable for every h > 0") +
                    "; over this span dt = " + number_text(*c.finite_span_dt, 6) +
                    " stays within the bound (bisected; a figure that shrinks as the span grows)";
  }
  // A run of its own rather than a comparison with the limit: the stable
  // dt need not form one interval.
  if (stiff && kFrameTime <= c.span) c.stable_at_frame_time = stable(kFrameTime);
  return c;
}

}  // namespace

Real theory_tolerance(const StabilitySettings& s) { return (s.grid_ratio - 1) + s.relative_tolerance; }

const char* stability_verdict(const StabilityCase& c, Real tolerance) {
  if (!c.bisected) return "not_bisected";
  if (!c.largest_stable_dt) return "unstable";
  // Stable at the search's end, and every dt below it: the figure is where
  // the search stopped, not a limit.
  if (c.search_end_stable && c.bisected_dt && *c.largest_stable_dt == *c.bisected_dt) return "no_limit_found";
  if (!c.theoretical_dt) return "no_theory";
  const Real ratio = *c.largest_stable_dt / *c.theoretical_dt;
  if (std::abs(ratio - 1) <= tolerance) return "as_theory";
  return ratio < 1 ? "below_theory" : "above_theory";
}

std::optional<LinearLimit> linear_stability_limit(const Problem& p, const IntegratorChoice& integrator, Real floor,
                                                  Real ceiling) {
  std::optional<LinearStepMap> map = LinearStepMap::make(p, integrator, floor);
  if (!map) return std::nullopt;
  return linear_limit_of(*map, floor, ceiling, Real{1.01}, {});
}

StabilityResult run_stability(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                              const StabilitySettings& settings, const RunControl& control) {
  const std::vector<Precision>& precisions = settings.precisions;
  require_precisions(precisions, problems, integrators, settings.float_subset);
  const std::vector<CaseSlot> jobs = study_cases(problems, integrators, precisions, settings.float_subset, control);
  std::vector<std::optional<Real>> frequencies(problems.size());
  for (std::size_t i = 0; i < problems.size(); ++i) {
    throw_if_interrupted(control.stop);
    const bool needed = std::any_of(jobs.begin(), jobs.end(), [i](const CaseSlot& job) { return job.problem == i; });
    if (needed) frequencies[i] = computed_frequency(problems[i]);
  }
  StabilityResult result;
  result.tolerance = theory_tolerance(settings);
  result.cases.resize(jobs.size());
  Progress progress("stability", jobs.size(), control.progress);
  parallel_for(jobs.size(), control.jobs, control.stop, [&](std::size_t n) {
    const CaseSlot& job = jobs[n];
    result.cases[n] = run_case(problems[job.problem], integrators[job.integrator], settings, frequencies[job.problem],
                               precisions[job.precision], control.stop);
    result.cases[n].case_index = job.index;
    progress.advance();
  });
  return result;
}

namespace {

std::string islands_text(const std::vector<StabilityCase::Island>& islands) {
  std::string out;
  for (const auto& i : islands) {
    out += (out.empty() ? "" : "; ") + number_text(i.low, 6) + " to " + number_text(i.high, 6);
  }
  return out;
}

}  // namespace

Table StabilityResult::table() const {
  Table t;
  t.name = "stability";
  t.title = "Stability: largest dt below which every dt is stable";
  // New columns go at the end: reports/odeval_report reads these by name,
  // and older tables must stay readable. precision, which names the case
  // with problem and integrator, stands beside them.
  t.columns = {"problem",        "integrator", "precision",   "span",        "largest_stable_dt",
               "theoretical_dt", "ratio",      "theory_note", "runs",        "stable_at_frame_time",
               "islands",        "linear_dt",  "resolution",  "verdict_code"};
  for (const auto& c : cases) {
    std::vector<Cell> row = {c.problem, c.integrator, precision_name(c.precision), c.span};
    if (c.largest_stable_dt) {
      row.emplace_back(*c.largest_stable_dt);
    } else {
      row.emplace_back(std::string(c.bisected ? "none" : "not bisected"));
    }
    row.emplace_back(c.theoretical_dt ? Cell{*c.theoretical_dt} : Cell{});
    row.emplace_back((c.largest_stable_dt && c.theoretical_dt) ? Cell{*c.largest_stable_dt / *c.theoretical_dt}
                                                               : Cell{});
    row.emplace_back(c.theory_note);
    row.emplace_back(static_cast<std::int64_t>(c.runs));
    row.emplace_back(c.stable_at_frame_time ? Cell{*c.stable_at_frame_time} : Cell{});
    row.emplace_back(islands_text(c.islands));
    if (c.linear_dt) {
      row.emplace_back(*c.linear_dt);
    } else {
      row.emplace_back(c.linear_unstable ? Cell{std::string("none")} : Cell{});
    }
    row.emplace_back(c.resolution);
    row.emplace_back(std::string(stability_verdict(c, tolerance)));
    add_row(t, c.case_index, std::move(row));
  }
  t.notes.push_back(
      "largest_stable_dt: every dt up to it stable (over the span the state stays finite and within 10 of its "
      "initial scale). Found by bisection to 0.1% (from theoretical_dt +-2% where a formula gives it, else from "
      "T/10 doubled or halved), then every dt below checked on a grid of ratio 1.01 (resolution): on spring "
      "problems up to 20 free particles by the growth over the span of the one-step map of the linearisation, down "
      "to the floor; else on [h/2, h] and at h/4, by the map's growth estimated by power iteration (larger spring "
      "problems) or by runs. A run confirms each instability the map shows; the lowest ends the stretch and its "
      "edge is bisected. islands: stable dt above it (grid resolution; the topmost ends at the bisection's "
      "result). \"none\": no stable dt down to the floor, or the linear map is unstable at every h (explicit "
      "Euler without damping), the finite span's figure then in theory_note.");
  t.notes.push_back(
      "theoretical_dt = (h w)_max / w_max: 2 for the symplectic Eulers and Verlet, 2 sqrt(2) for rk4, 1.5734 for "
      "forest-ruth; w_max stated on undamped springs, computed (largest eigenvalue of M^-1 K at t0) on stiff "
      "problems; elsewhere the linear limit. linear_dt: the smallest h where the spectral radius of the one-step map "
      "of the linearisation at t0 exceeds 1 (bisected to 1e-6; \"none\": already at the floor). Implicit methods: "
      "A-stable, no linear limit (a measured limit is nonlinear: where Newton stops converging, or the midpoint "
      "rule's energy instability). xpbd: no linear limit on spring problems either (its projection, not a force, holds "
      "the springs, so the linearised force has no map for it: its every dt is checked by runs). stable_at_frame_time: "
      "one run at dt = 1/60 s, stiff problems only (\"not "
      "bisected\": an implicit method on a stiff problem, run at the frame time only).");
  t.notes.push_back(
      "verdict_code: as_theory where largest_stable_dt / theoretical_dt is within " + number_text(100 * tolerance, 3) +
      "% of 1 (what the study resolves: the bisection's tolerance, 0.1% by default, plus the step of the grid "
      "below it, 1%, between whose points an instability is unseen), below_theory or above_theory beyond it; "
      "no_theory: a measured limit, no "
      "formula; unstable: \"none\"; not_bisected; no_limit_found: every dt up to the span stable, so "
      "largest_stable_dt is where the search stopped (the first doubling at or past the span, bisected against "
      "the one below), not a limit (the implicit methods and xpbd on the springs).");
  if (std::any_of(cases.begin(), cases.end(),
                  [](const StabilityCase& c) { return c.precision == Precision::float_precision; })) {
    t.notes.push_back(
        "precision: each (problem, integrator, precision) is its own case. In float the runs step in float (the "
        "system and initial state rounded to float once) and are judged in double by the same bound; "
        "theoretical_dt and linear_dt are the method's, the same in either precision. On a linear problem float's "
        "rounding moves a limit by far less than the bisection resolves; it can move it where the growth per step "
        "is itself of the order of the rounding, and on a nonlinear network, whose runs near the edge follow "
        "another trajectory in float (docs/stability.md#in-float).");
  }
  return t;
}

}  // namespace odeval::runs

#pragma once
// The energy-drift study (docs/studies.md): long runs, the relative
// energy error (or, with damping or drag, the energy budget
// |E(t) + W(t) - E(0)| / E_s) sampled at times that cannot alias with a
// period, its maximum and final value, the growth of its envelope and a
// class: bounded, secular (power law t^p), exponential (exp(r t)) or diverged.
// Also the position error against time and the momentum drifts.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/precision.hpp>

#include <limits>
#include <optional>
#include <string_view>
#include <vector>

namespace odeval::runs {

struct DriftSettings {
  std::vector<Real> dts;        // empty: the problem's drift_dt
  std::optional<Real> periods;  // span in the problem's time scale
  std::optional<Real> t_end;    // or an explicit span
  int samples = 240;            // sample times per run
  bool position_error = true;   // against the problem's reference (where its run settings allow)
  std::string reference;        // empty: default_reference
  // rtol = atol (scaled by L and V) of a numerical reference for the
  // position errors; 0: the reference's default. The reference's error is
  // measured (reference_error.hpp), and a position error within 100 times
  // it is flagged in the status.
  Real reference_tolerance = 0;
  // Each (problem, dt, integrator, precision) is its own case; a float case
  // rounds the system and initial state to float once and steps in float,
  // its energies and positions taken in double from the converted state
  // (docs/precision.md). In float only the cases float_subset includes.
  std::vector<Precision> precisions{Precision::double_precision};
  FloatSubset float_subset{};
};

// Energy errors below this (in energy scales) are rounding in a double run.
inline constexpr Real kDoubleRoundingLevel = 1e-11;

// The energy's sensitivity to rounding at state `s` (docs/precision.md): the
// sum over the free particles' coordinates q of |q dE/dq|, i.e.
// |x_c f_c| + m v_c^2, over the energy scale. Rounding every coordinate by
// u of itself moves the energy by at most u times it.
[[nodiscard]] Real rounding_sensitivity(const Problem& p, const State& s, Real t);

// The rounding level of a run's energy error, in energy scales
// (docs/drift.md): in double the fixed kDoubleRoundingLevel; in float
// 3 u sqrt(n) G (u = 2^-24, n the run's steps, G the largest
// rounding_sensitivity over the run), at least 5.2 standard deviations of
// the energy's rounding walk, and never below the double level (the
// energies are evaluated in double).
[[nodiscard]] Real drift_rounding_level(Precision precision, std::int64_t steps, Real sensitivity);

enum class DriftClass { bounded, secular, exponential, diverged };
[[nodiscard]] const char* to_string(DriftClass c);

struct DriftSample {
  Real t;
  Real energy_error;    // |E + W - E0| / E_s
  Real position_error;  // NaN when not computed
  Real energy_change;   // (E + W - E0) / E_s, signed: a method that damps loses energy
  // log((E + W) / E0): the exponent of a geometric growth or decay (NaN where
  // the ratio is not positive, or E0 or E + W is at the rounding level).
  Real log_energy_ratio = std::numeric_limits<Real>::quiet_NaN();
  // Against the reference, where one is measured (NaN otherwise): the
  // mass-weighted mean displacement of the free particles from it, in
  // length scales (the direction of an error: free fall's Euler variants
  // land above or below), and on a free undamped oscillator the phase
  // error in radians, in (-pi, pi]: positive when the method leads.
  Vec3 position_offset = Vec3::Constant(std::numeric_limits<Real>::quiet_NaN());
  Real phase_error = std::numeric_limits<Real>::quiet_NaN();
};

// The phase error of `s` against the exact state `exact` on a problem whose
// closed form is an undamped 1-D oscillator (phase theta with
// xi = A sin theta, xi' = A w cos theta); NaN on any other problem.
[[nodiscard]] Real oscillator_phase_error(const Problem& p, const State& s, const State& exact);

// The sign of the energy change over a run: "loss" when every sample lies
// below E0 (backward Euler damps every oscillation, rk4 slightly), "gain"
// when every one lies above, "mixed" otherwise, "rounding" when the change
// never leaves the rounding level (`rounding_level` of the energy scale:
// drift_rounding_level). The class says how the error grows; the trend says
// which way.
[[nodiscard]] const char* energy_trend(const std::vector<DriftSample>& samples,
                                       Real rounding_level = kDoubleRoundingLevel);

struct EnvelopeFit {
  DriftClass kind = DriftClass::bounded;
  Real exponent = 0;  // power-law p of the envelope
  // Exponential rate r (1 / time): the slope of log((E + W) / E0) against t
  // where that series is given, else of the envelope's log.
  Real rate = 0;
};

// Classifies an energy-error series (t > 0 increasing, finite), docs/drift.md.
// The envelope is the maximum over 8 equal windows of the span; the first
// window (the transient from E(0)) is left out of the power-law fit.
//   - bounded: the error never leaves the rounding level (`rounding_level`
//     of the energy scale, drift_rounding_level: there its growth is the
//     random walk of rounding, t^(1/2), not drift), or none of the rules below holds and the envelope's
//     power-law exponent is below 0.3;
//   - exponential: with `log_ratio` (log((E + W) / E0) at every sample, NaN
//     where undefined) and `e0` (|E0| / E_s): a line r t + a fitted to the
//     defined log_ratio (at least 16 samples) predicts the error,
//     e0 |e^{r t + a} - 1|, closer than the power law fitted to the envelope
//     (in log, sample by sample where the error is above rounding), and
//     |r| t_last >= 0.25 (t_last: the last defined sample). Without them the
//     envelope's own log is fitted by a line in t, which must beat the power
//     law and grow by e^3;
//   - secular otherwise: power law t^p, p the exponent.
[[nodiscard]] EnvelopeFit classify_envelope(const std::vector<Real>& t, const std::vector<Real>& error,
                                            const std::vector<Real>& log_ratio = {}, Real e0 = 0,
                                            Real rounding_level = kDoubleRoundingLevel);

// The rate of log(E / E0) that theory gives, where it is known: the
// integrators whose one-step map multiplies a harmonic oscillator's energy
// by a fixed factor g(h w) (explicit Euler 1 + (h w)^2, rk4
// 1 - (h w)^6 / 72 + (h w)^8 / 576, backward Euler and its linearised forms
// 1 / (1 + (h w)^2), xpbd with s substeps (1 + (h w / s)^2)^-s): ln g / h;
// and 0 for the symplectic methods, whose energy error stays bounded. Known
// on problems whose closed form is an undamped, undriven oscillator and that
// move one particle; empty elsewhere.
[[nodiscard]] std::optional<Real> theoretical_energy_rate(const Problem& p, std::string_view integrator, Real h);

// The class theory expects of `integrator` on `p` over `span`, where it says
// one (docs/studies.md), from the integrator's traits and the problem's forces,
// never from a run:
//   - where the energy factor per step is known (`rate`, the theoretical
//     rate of theoretical_energy_rate): bounded for a rate of 0, else
//     exponential when |rate| span >= 0.25 (the classification's threshold),
//     secular below it (rk4 on the spring);
//   - otherwise on a conservative problem (position-only forces, no drive):
//     bounded for a symplectic method, secular for rk4;
//   - nothing elsewhere: with damping, drag or a drive the measure is the
//     budget E + W, of which none of these theories speaks.
[[nodiscard]] std::optional<DriftClass> expected_drift_class(const Problem& p, const IntegratorTraits& integrator,
                                                             std::optional<Real> rate, Real span);

struct DriftCase {
  std::int64_t case_index = 0;  // in the unsharded run
  std::string problem;
  std::string integrator;
  Precision precision = Precision::double_precision;
  Real dt = 0;
  Real t_end = 0;       // t0 + n dt, where the last step ends
  Real t_end_miss = 0;  // t_end minus the requested end (0 when dt divides the span)
  bool budget = false;  // dissipative: the energy budget is measured
  std::vector<DriftSample> samples;
  Real max_energy_error = 0;
  Real final_energy_error = 0;
  Real max_position_error = 0;
  Real max_momentum_drift = 0;          // NaN where the problem does not conserve it
  Real max_angular_momentum_drift = 0;  // likewise
  EnvelopeFit fit;
  // The largest rounding_sensitivity over the initial state and the samples,
  // and the level the class and the trend were judged at
  // (drift_rounding_level of the case's precision and steps).
  Real rounding_sensitivity = 0;
  Real rounding_level = kDoubleRoundingLevel;
  std::optional<Real> theoretical_rate;      // theoretical_energy_rate, where known
  std::optional<DriftClass> expected_class;  // expected_drift_class, where theory says one
  // For a diverged run: how the error grew until then, classified on a
  // second run over the steps before the divergence, sampled as densely as a
  // whole run (explicit Euler on the spring: exponential at its rate).
  std::optional<EnvelopeFit> growth_before_divergence;
  bool diverged = false;
  Real diverged_at = 0;
  std::string diverged_by;  // the blow-up: non-finite state, excursion or energy gain
  std::string failure;      // a failed step's message (an implicit method's Newton iteration)
  std::string reference_failure;
  std::int64_t steps = 0;  // taken (up to the divergence)
  std::uint64_t force_evaluations = 0;
  LinearAlgebraWork linear_algebra;  // an implicit method's Jacobians, factorisations, solves
  // The reference's measured position error over the run's samples (NaN
  // where no position error is measured, or the reference's is unknown).
  Real reference_error = std::numeric_limits<Real>::quiet_NaN();
  bool position_error_unresolved = false;  // within 100 x the reference's error, or that error unknown
  Real wall_seconds = 0;
};

struct DriftResult {
  std::vector<DriftCase> cases;
  // The position errors' references, one per (problem, dt) measured, in
  // problem then dt order.
  std::vector<references::ProblemReference> references;
  [[nodiscard]] output::Table summary_table() const;
  [[nodiscard]] output::Table series_table() const;  // every sample, for the plots
  [[nodiscard]] bool complete() const;
};

// Throws std::invalid_argument on a bad dt or span, or on a float case that
// has no float form (require_precisions).
[[nodiscard]] DriftResult run_drift(const std::vector<Problem>& problems,
                                    const std::vector<execution::IntegratorChoice>& integrators,
                                    const DriftSettings& settings, const execution::RunControl& control);

}  // namespace odeval::runs

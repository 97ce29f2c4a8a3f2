#pragma once
// The energy-drift study (docs/studies.md): long runs, the relative
// energy error (or, with damping or drag, the energy budget
// |E(t) + W(t) - E(0)| / E_s) sampled at times that cannot alias with a
// period, its maximum and final value, the growth of its envelope and a
// class: bounded, secular (power law t^p), exponential (exp(r t)) or diverged.
// Also the position error against time and the momentum drifts.

#include <odeval/studies/problem_reference.hpp>
#include <odeval/studies/study_inputs.hpp>
#include <odeval/studies/table.hpp>

#include <limits>
#include <optional>
#include <vector>

namespace odeval {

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
};

enum class DriftClass { bounded, secular, exponential, diverged };
[[nodiscard]] const char* to_string(DriftClass c);

struct DriftSample {
  Real t;
  Real energy_error;    // |E + W - E0| / E_s
  Real position_error;  // NaN when not computed
  Real energy_change;   // (E + W - E0) / E_s, signed: a method that damps loses energy
};

// The sign of the energy change over a run: "loss" when every sample lies
// below E0 (backward Euler damps every oscillation, rk4 slightly), "gain"
// when every one lies above, "mixed" otherwise, "rounding" when the change
// never leaves the rounding level (1e-11 of the energy scale). The class says
// how the error grows; the trend says which way.
[[nodiscard]] const char* energy_trend(const std::vector<DriftSample>& samples);

struct EnvelopeFit {
  DriftClass kind = DriftClass::bounded;
  Real exponent = 0;  // power-law p of the envelope
  Real rate = 0;      // exponential rate r (1 / time)
};

// Classifies an energy-error series (t > 0 increasing, finite).
// The envelope is the maximum over 8 equal windows of the span; the first
// window (the transient from E(0)) is left out of the fits. Bounded: the
// envelope's power-law exponent is below 0.3. Exponential: the log of the
// envelope is fitted better by a line in t than in log t, and grows by more
// than e^3 over the span. Secular otherwise. An error that stays below 1e-11
// (of the energy scale) throughout is bounded too: at that level its growth
// is the random walk of rounding (t^(1/2)), not drift (implicit midpoint on
// the oscillator).
[[nodiscard]] EnvelopeFit classify_envelope(const std::vector<Real>& t, const std::vector<Real>& error);

struct DriftCase {
  std::int64_t case_index = 0;  // in the unsharded run
  std::string problem;
  std::string integrator;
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
  // For a diverged run with enough samples before it: how the error grew
  // until then (explicit Euler: secular, t^1, as e^{h w^2 t} - 1 starts).
  std::optional<EnvelopeFit> growth_before_divergence;
  bool diverged = false;
  Real diverged_at = 0;
  std::string failure;  // a failed step's message (an implicit method's Newton iteration)
  std::string reference_failure;
  std::int64_t steps = 0;  // taken (up to the divergence)
  std::uint64_t force_evaluations = 0;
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
  std::vector<ProblemReference> references;
  [[nodiscard]] Table summary_table() const;
  [[nodiscard]] Table series_table() const;  // every sample, for the plots
  [[nodiscard]] bool complete() const;
};

// Throws std::invalid_argument on a bad dt or span.
[[nodiscard]] DriftResult run_drift(const std::vector<Problem>& problems,
                                    const std::vector<IntegratorChoice>& integrators, const DriftSettings& settings,
                                    const RunControl& control);

}  // namespace odeval

#pragma once
// Accuracy gates: bounds that an integrator (or a reference solver) must meet
// on a problem, read from a gates file (docs/gates.md describes the
// format; studies/gates/gates.json holds the default gates).
//
// Reading is in two steps so that a gates file can be checked without
// running anything: parse_gates checks the file's shape (types, keys, ranges)
// and check_gates checks the names it uses against the problems and
// integrators at hand. Both throw GateFileError naming the file, the place (a
// JSON pointer such as /gates/3/metric, or line:column for malformed JSON),
// what was found and what was expected.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/runs/precision.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::gates {

class GateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kGatesSchemaVersion = 1;

enum class GateMetric {
  order,                   // fitted order of the position (or velocity) error within [min, max]
  energy_error,            // max relative energy error (energy budget when dissipative) at dt over the span <= max
  drift_class,             // class of the energy-error envelope at dt over the span == expect
  position_error,          // max scaled position error at dt over the span <= max
  momentum_drift,          // max |P(t) - P(0)| / P_s at dt over the span <= max
  angular_momentum_drift,  // max |L(t) - L(0)| / L_s at dt over the span <= max
  reference_agreement,     // a reference solver against the closed form: max scaled error <= max
  stable_dt,               // largest stable dt >= min
  // The signed metrics (min and/or max, of either sign): where the sign of
  // an error separates schemes whose magnitudes agree.
  energy_rate,         // slope of log((E + W) / E0) against t at dt over the span, in [min, max]
  energy_change_mean,  // mean over the samples of (E + W - E0) / E_s at dt over the span
  position_bias,       // (x - x_ref) . direction / L at the end of the run, mass-weighted over free particles
  phase_error,         // phase error (rad) at the end of the run on an undamped oscillator: > 0 leads
};
[[nodiscard]] const char* to_string(GateMetric m);

// A span of simulated time: the end time `t_end` (the problem starts at t0)
// or a number of `periods` (the problem's time scale) after t0. Empty: the
// metric's default (the problem's convergence span for orders, its drift span
// for long runs and stability, 10 periods for reference agreement).
struct GateSpan {
  std::optional<Real> t_end;
  std::optional<Real> periods;
  [[nodiscard]] bool operator==(const GateSpan&) const = default;
};

struct Gate {
  std::string name;   // unique in the file; default "<problem>/<integrator or reference>/<metric>"
  std::string where;  // its JSON pointer in the file, for messages ("/gates/3")
  std::string why;    // the theory behind the bound and its margin
  std::string problem;
  std::string integrator;  // the integrator gated (all metrics but reference_agreement)
  std::string reference;   // the reference solver gated (reference_agreement)
  GateMetric metric = GateMetric::order;
  // The scalar the integrator steps in (docs/precision.md): the problem
  // rounded to float at the start, measured against the same double
  // reference. A reference is gated in double only.
  runs::Precision precision = runs::Precision::double_precision;
  std::optional<Real> min;
  std::optional<Real> max;
  std::string expect;                  // drift_class: "bounded", "secular" or "exponential"
  std::string component = "position";  // order: "position" or "velocity"
  std::optional<Real> dt;              // the long-run metrics
  std::optional<Vec3> direction;       // position_bias: a unit vector
  GateSpan span;
  // order: the dt ladder dt_max / 2^k, k = 0 .. levels - 1 (default: the
  // problem's). `dt_max_scale` multiplies the problem's dt_max instead: a power
  // of two keeps every dt dividing the output interval exactly.
  std::optional<Real> dt_max;
  std::optional<Real> dt_max_scale;
  std::optional<int> levels;
};

struct GateFile {
  std::string source;  // the file name used in messages
  std::vector<Gate> gates;
};

// Checks the shape of a gates file; `source` names it in messages.
[[nodiscard]] GateFile parse_gates(std::string_view text, std::string_view source);
// Reads and parses a file; an unreadable file is a GateFileError too.
[[nodiscard]] GateFile read_gates(const std::filesystem::path& file);

// The default gates (studies/gates/gates.json, compiled in).
[[nodiscard]] GateFile default_gates();

// The default gates of integrators that are not built in (plugins), from
// what each claims (IntegratorTraits): its order on spring,
// kepler-eccentric and spring-driven (a force of t: each stage must see its
// own time), its order with velocity-dependent forces on
// spring-damped-under (each within 0.2), and, when it claims to be
// symplectic, a bounded energy error on spring and kepler-eccentric and the
// angular momentum conserved to 1e-10 on kepler-eccentric, at the dt of the
// built-in methods' default gates.
[[nodiscard]] GateFile claimed_gates(const std::vector<execution::IntegratorChoice>& integrators);

// What gates run on: problems by name and the integrators that can be gated.
// The default is the built-in catalog; a user adds their own integrators, a
// test swaps in a deliberately wrong one under a built-in name.
struct GateEnvironment {
  std::function<Problem(const std::string& name)> problem;  // throws std::invalid_argument on an unknown name
  std::vector<std::string> problem_names;
  std::vector<execution::IntegratorChoice> integrators;
};
[[nodiscard]] GateEnvironment builtin_gate_environment();

// Checks every name against the environment (problems, integrators,
// references) and the metric against the problem (a momentum gate on a
// problem that does not conserve momentum, an order gate whose ladder does not
// divide the output interval); throws GateFileError.
void check_gates(const GateFile& file, const GateEnvironment& env);

}  // namespace odeval::gates

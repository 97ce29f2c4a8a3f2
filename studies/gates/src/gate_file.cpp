// Reading and checking gates files (docs/gates.md).
#include <odeval/gates/gate_run.hpp>
#include <odeval/problems/catalog.hpp>

// The scene reader's JSON helpers, shared through a private include path.
#include <odeval/core/number_text.hpp>
#include <odeval/json_input/did_you_mean.hpp>
#include <odeval/json_input/json_node.hpp>
#include "odeval_default_gates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <variant>

namespace odeval::gates {

using execution::all_builtin_integrators;
using json_input::Node;
using runs::convergence_ladder;

namespace {

using json_input::Node;

[[noreturn]] void raise_gate_error(const std::string& message) { throw GateFileError(message); }

// In the order of GateMetric.
constexpr std::array<std::string_view, 12> kMetricNames = {
    "order",          "energy_error",           "drift_class",         "position_error",
    "momentum_drift", "angular_momentum_drift", "reference_agreement", "stable_dt",
    "energy_rate",    "energy_change_mean",     "position_bias",       "phase_error"};

GateMetric read_metric(const Node& node) {
  const std::string name = node.string();
  const auto it = std::find(kMetricNames.begin(), kMetricNames.end(), name);
  if (it == kMetricNames.end()) {
    node.fail("unknown metric '" + name + "'" + json_input::did_you_mean(name, kMetricNames) +
              " (expected one of: " + json_input::join_names(kMetricNames) + ")");
  }
  return static_cast<GateMetric>(it - kMetricNames.begin());
}

// Which optional keys each metric reads; any other key is a mistake.
struct MetricKeys {
  bool integrator = true;  // else reference
  bool needs_min = false;
  bool needs_max = false;
  bool dt = false;  // required
  bool expect = false;
  bool ladder = false;         // component, dt_max, levels
  bool signed_bounds = false;  // min and/or max (at least one), of either sign
  bool direction = false;      // required
};

MetricKeys keys_of(GateMetric m) {
  switch (m) {
    case GateMetric::order:
      return {.needs_min = true, .needs_max = true, .ladder = true};
    case GateMetric::energy_error:
    case GateMetric::position_error:
    case GateMetric::momentum_drift:
    case GateMetric::angular_momentum_drift:
      return {.needs_max = true, .dt = true};
    case GateMetric::drift_class:
      return {.dt = true, .expect = true};
    case GateMetric::reference_agreement:
      return {.integrator = false, .needs_max = true};
    case GateMetric::stable_dt:
      return {.needs_min = true};
    case GateMetric::energy_rate:
    case GateMetric::energy_change_mean:
    case GateMetric::phase_error:
      return {.dt = true, .signed_bounds = true};
    case GateMetric::position_bias:
      return {.dt = true, .signed_bounds = true, .direction = true};
  }
  return {};
}

void reject(const Node& gate, std::string_view key, GateMetric m) {
  if (const auto n = gate.find(key)) {
    n->fail("key '" + std::string(key) + "' does not apply to metric '" + to_string(m) + "'");
  }
}

Gate read_gate(const Node& node) {
  node.expect_object({"name", "why", "problem", "integrator", "reference", "metric", "min", "max", "expect",
                      "component", "dt", "t_end", "periods", "dt_max", "dt_max_scale", "levels", "direction",
                      "precision"});
  Gate g;
  g.where = node.where();
  g.metric = read_metric(node.at("metric"));
  const MetricKeys keys = keys_of(g.metric);
  g.problem = node.at("problem").string();
  if (keys.integrator) {
    g.integrator = node.at("integrator").string();
    reject(node, "reference", g.metric);
  } else {
    g.reference = node.at("reference").string();
    reject(node, "integrator", g.metric);
  }
  if (const auto n = node.find("why")) g.why = n->string();
  if (const auto n = node.find("precision")) {
    if (!keys.integrator) n->fail("a reference is gated in double only: 'precision' applies to integrators");
    g.precision = runs::parse_precisions(n->choice({"double", "float"})).front();
  }

  // Bounds: a lower bound may be zero or negative only for orders.
  const auto bound = [&](std::string_view key, bool needed) -> std::optional<Real> {
    if (!needed) {
      reject(node, key, g.metric);
      return std::nullopt;
    }
    const Node n = node.at(key);
    return g.metric == GateMetric::order ? n.finite() : n.positive();
  };
  if (keys.signed_bounds) {
    if (!node.has("min") && !node.has("max")) {
      node.fail("metric '" + std::string(to_string(g.metric)) + "' needs a bound: expected 'min', 'max' or both");
    }
    if (const auto n = node.find("min")) g.min = n->finite();
    if (const auto n = node.find("max")) g.max = n->finite();
  } else {
    g.min = bound("min", keys.needs_min);
    g.max = bound("max", keys.needs_max);
  }
  if (g.min && g.max && !(*g.min < *g.max)) {
    node.at("max").fail("expected a bound above min = " + number_text(*g.min) + ", found " + number_text(*g.max));
  }

  if (keys.dt) {
    g.dt = node.at("dt").positive();
  } else {
    reject(node, "dt", g.metric);
  }
  if (keys.direction) {
    const Node n = node.at("direction");
    g.direction = n.vec3();
    if (std::abs(g.direction->norm() - 1) > 1e-12) {
      n.fail("expected a unit vector, found one of length " + number_text(g.direction->norm()));
    }
  } else {
    reject(node, "direction", g.metric);
  }
  if (keys.expect) {
    g.expect = node.at("expect").choice({"bounded", "secular", "exponential"});
  } else {
    reject(node, "expect", g.metric);
  }
  if (keys.ladder) {
    if (const auto n = node.find("component")) g.component = n->choice({"position", "velocity"});
    if (node.has("dt_max") && node.has("dt_max_scale")) {
      node.at("dt_max_scale").fail("expected either 'dt_max' or 'dt_max_scale', found both");
    }
    if (const auto n = node.find("dt_max")) g.dt_max = n->positive();
    if (const auto n = node.find("dt_max_scale")) g.dt_max_scale = n->positive();
    if (const auto n = node.find("levels")) {
      const long long levels = n->integer();
      if (levels < 2 || levels > 24) n->fail_expected("an integer from 2 to 24 (ladder levels)");
      g.levels = static_cast<int>(levels);
    }
  } else {
    for (std::string_view key : {"component", "dt_max", "dt_max_scale", "levels"}) reject(node, key, g.metric);
  }
  if (node.has("t_end") && node.has("periods")) {
    node.at("periods").fail("expected either 't_end' or 'periods', found both");
  }
  if (const auto n = node.find("t_end")) g.span.t_end = n->positive();
  if (const auto n = node.find("periods")) g.span.periods = n->positive();

  const std::string subject = keys.integrator ? g.integrator : g.reference;
  const std::string in_float = g.precision == runs::Precision::float_precision ? "/float" : "";
  g.name =
      node.has("name") ? node.at("name").string() : g.problem + "/" + subject + in_float + "/" + to_string(g.metric);
  if (g.name.empty()) node.at("name").fail_expected("a non-empty name");
  return g;
}

std::string closest_suggestion(const std::string& word, const std::vector<std::string>& names) {
  std::vector<std::string_view> views(names.begin(), names.end());
  return json_input::did_you_mean(word, views);
}

std::string joined(const std::vector<std::string>& names) {
  std::vector<std::string_view> views(names.begin(), names.end());
  return json_input::join_names(views);
}

}  // namespace

const char* to_string(GateMetric m) { return kMetricNames[static_cast<std::size_t>(m)].data(); }

GateFile parse_gates(std::string_view text, std::string_view source) {
  const nlohmann::json doc = json_input::parse_json(text, source, raise_gate_error);
  const Node root(doc, source, "", raise_gate_error);
  root.expect_object({"schema_version", "description", "gates"});
  const Node version = root.at("schema_version");
  if (!version.value().is_number_integer() || version.integer() != kGatesSchemaVersion) {
    version.fail_expected(std::to_string(kGatesSchemaVersion));
  }
  if (const auto d = root.find("description")) (void)d->string();
  const Node list = root.at("gates");
  list.expect_array();
  if (list.size() == 0) list.fail("expected at least one gate, found none");
  GateFile file;
  file.source = std::string(source);
  std::map<std::string, std::string> seen;  // name -> where
  for (std::size_t i = 0; i < list.size(); ++i) {
    Gate g = read_gate(list[i]);
    if (const auto [it, fresh] = seen.emplace(g.name, g.where); !fresh) {
      list[i].fail("duplicate gate name '" + g.name + "' (first at " + it->second + ")");
    }
    file.gates.push_back(std::move(g));
  }
  return file;
}

GateFile read_gates(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GateFileError(file.string() + ": cannot open the gates file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw GateFileError(file.string() + ": cannot read the gates file");
  return parse_gates(text.str(), file.string());
}

GateFile default_gates() { return parse_gates(default_gates_json(), "studies/gates/gates.json (built in)"); }

GateEnvironment builtin_gate_environment() {
  GateEnvironment env;
  env.problem = [](const std::string& name) { return make_problem(name); };
  for (const auto& e : problem_catalog()) env.problem_names.emplace_back(e.name);
  env.integrators = all_builtin_integrators();
  return env;
}

void check_gates(const GateFile& file, const GateEnvironment& env) {
  std::vector<std::string> integrators;
  for (const auto& c : env.integrators) {
    // Two integrators under one name would make every verdict on it ambiguous.
    if (std::find(integrators.begin(), integrators.end(), c.name) != integrators.end()) {
      throw std::invalid_argument("gates: two integrators are registered as '" + c.name +
                                  "': replace the entry rather than adding a second");
    }
    integrators.push_back(c.name);
  }
  std::vector<std::string> references;
  for (const auto& e : reference_catalog()) references.emplace_back(e.name);
  std::map<std::string, Problem> problems;

  for (const Gate& g : file.gates) {
    const auto fail = [&](std::string_view key, const std::string& what) {
      throw GateFileError(file.source + ": " + g.where + "/" + std::string(key) + ": " + what);
    };
    const auto require_known = [&](std::string_view key, const std::string& name,
                                   const std::vector<std::string>& known) {
      if (std::find(known.begin(), known.end(), name) != known.end()) return;
      fail(key, "unknown " + std::string(key) + " '" + name + "'" + closest_suggestion(name, known) +
                    " (expected one of: " + joined(known) + ")");
    };
    require_known("problem", g.problem, env.problem_names);
    // A gate names an integrator or a reference, never both (parse_gates).
    if (!g.integrator.empty()) require_known("integrator", g.integrator, integrators);
    if (g.precision == runs::Precision::float_precision) {
      const auto choice = std::find_if(env.integrators.begin(), env.integrators.end(),
                                       [&](const auto& c) { return c.name == g.integrator; });
      if (!choice->make_float) {
        fail("precision",
             "'" + g.integrator + "' has no float form (only the explicit methods and xpbd exist in float)");
      }
    }
    if (!g.reference.empty()) require_known("reference", g.reference, references);
    auto it = problems.find(g.problem);
    if (it == problems.end()) it = problems.emplace(g.problem, env.problem(g.problem)).first;
    const Problem& p = it->second;
    if (g.precision == runs::Precision::float_precision) {
      try {
        runs::require_precisions({g.precision}, {p}, {});
      } catch (const std::invalid_argument& e) {
        fail("precision", "'" + g.problem + "': " + e.what());
      }
    }
    switch (g.metric) {
      case GateMetric::reference_agreement:
        if (!p.exact) fail("problem", "'" + g.problem + "' has no closed form to check the reference against");
        break;
      case GateMetric::order:
        try {
          (void)convergence_ladder(p, convergence_settings(g, p));
        } catch (const std::invalid_argument& e) {
          fail(g.dt_max ? "dt_max" : g.dt_max_scale ? "dt_max_scale" : "levels", e.what());
        }
        break;
      case GateMetric::energy_error:
      case GateMetric::drift_class:
      case GateMetric::position_error:
      case GateMetric::momentum_drift:
      case GateMetric::angular_momentum_drift:
      case GateMetric::energy_rate:
      case GateMetric::energy_change_mean:
      case GateMetric::position_bias:
      case GateMetric::phase_error: {
        if (g.metric == GateMetric::phase_error) {
          const auto* form = p.closed_form ? std::get_if<OscillatorMapping>(&*p.closed_form) : nullptr;
          if (!form || form->oscillator.c != 0) {
            fail("metric", "'" + g.problem + "' is not an undamped oscillator with a closed form: no phase to measure");
          }
        }
        if (g.metric == GateMetric::position_bias && !p.run.drift_position_error) {
          fail("metric", "'" + g.problem + "' measures no position error over long runs (drift_position_error off)");
        }
        if (g.metric == GateMetric::momentum_drift && !p.conserves_momentum) {
          fail("metric", "'" + g.problem + "' does not conserve momentum (external forces or pinned particles)");
        }
        if (g.metric == GateMetric::angular_momentum_drift && !p.conserves_angular_momentum) {
          fail("metric", "'" + g.problem + "' does not conserve angular momentum");
        }
        const Real end = g.span.t_end     ? *g.span.t_end
                         : g.span.periods ? p.t0 + *g.span.periods * p.scales.time
                                          : p.run.drift_t_end;
        if (!(end > p.t0)) fail("t_end", "expected an end time after the problem's t0 = " + number_text(p.t0));
        if (*g.dt > end - p.t0) {
          fail("dt", "dt = " + number_text(*g.dt) + " is longer than the span " + number_text(end - p.t0));
        }
        break;
      }
      case GateMetric::stable_dt:
        break;
    }
  }
}

}  // namespace odeval::gates

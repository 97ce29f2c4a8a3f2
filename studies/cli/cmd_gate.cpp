// odeval gate: run the accuracy gates of a gates file (default: the built-in
// studies/gates/gates.json) and say which pass.
#include "common.hpp"

#include <odeval/execution/parallel.hpp>
#include <odeval/gates/gate_run.hpp>

#include <iostream>

namespace odeval::cli {

using execution::IntegratorChoice;
using execution::RunControl;
using gates::builtin_gate_environment;
using gates::check_gates;
using gates::claimed_gates;
using gates::default_gates;
using gates::Gate;
using gates::GateEnvironment;
using gates::GateFile;
using gates::GateReport;
using gates::read_gates;
using gates::run_gates;
using output::prepare_output_dir;
using output::Table;
using output::to_csv;
using output::to_json;
using output::to_markdown;
using output::write_atomically;

namespace {

struct Args {
  std::string gates;  // empty: the built-in default gates
  std::string junit;
  std::vector<std::string> plugins;
  std::vector<std::string> only;
  bool list = false;
  std::optional<unsigned> jobs;  // none: all cores
  std::string format;
  CacheOptions cache;
};

GateFile selected(GateFile file, const std::vector<std::string>& only) {
  if (only.empty()) return file;
  std::vector<Gate> kept;
  for (auto& g : file.gates) {
    for (const auto& part : only) {
      if (g.name.find(part) != std::string::npos) {
        kept.push_back(std::move(g));
        break;
      }
    }
  }
  if (kept.empty()) throw UsageError("--only: no gate name in " + file.source + " contains the given text");
  file.gates = std::move(kept);
  return file;
}

void print(const Table& t, const std::string& format) {
  if (format == "csv") {
    std::cout << to_csv(t);
  } else if (format == "json") {
    std::cout << to_json(t, nlohmann::json::object()).dump(2) << "\n";
  } else {
    std::cout << to_markdown(t);
  }
}

int run(const Args& a, const std::stop_token& stop) {
  GateEnvironment env = builtin_gate_environment();
  std::vector<IntegratorChoice> plugins = load_plugins(a.plugins);
  for (const auto& p : plugins) env.integrators.push_back(p);
  // Plugins without a gates file get the gates of their claims; the built-in
  // integrators, the default gates.
  GateFile file = selected(!a.gates.empty()   ? read_gates(a.gates)
                           : !plugins.empty() ? claimed_gates(plugins)
                                              : default_gates(),
                           a.only);
  check_gates(file, env);  // a bad file fails before any output is prepared
  if (a.list) {
    Table t;
    t.name = "gates";
    t.title = "Gates in " + file.source;
    t.columns = {"gate", "problem", "subject", "metric", "why"};
    for (const auto& g : file.gates) {
      t.rows.push_back(
          {g.name, g.problem, g.integrator.empty() ? g.reference : g.integrator, to_string(g.metric), g.why});
    }
    print(t, a.format);
    return 0;
  }
  // A bad --jobs or --cache-dir fails before any output.
  const RunControl rc{.jobs = jobs_or_all_cores(a.jobs), .references = a.cache.open(), .stop = stop};
  if (!a.junit.empty()) {
    const std::filesystem::path parent = std::filesystem::path(a.junit).parent_path();
    if (!parent.empty()) prepare_output_dir(parent);
  }
  const GateReport report = run_gates(file, env, rc);
  report_reference_work("gate", *rc.references);
  print(report.table(), a.format);
  if (!a.junit.empty()) write_atomically(a.junit, report.junit_xml());
  std::cerr << "odeval gate: " << report.results.size() - report.failures() << " of " << report.results.size()
            << " gates passed";
  if (!report.all_pass()) {
    std::cerr << "; failed:";
    for (const auto& r : report.results) {
      if (!r.pass) std::cerr << " " << r.gate.name;
    }
  }
  std::cerr << "\n";
  return report.all_pass() ? 0 : kExitFailure;
}

}  // namespace

void add_gate(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "gate",
      "Run accuracy gates: bounds on orders, energy errors, drift classes, errors, momentum drifts, reference "
      "agreement and stable steps. Exit status 0 when every gate passes, 1 when any fails, 2 on a bad gates file, 4 "
      "when "
      "the --junit file cannot be written.");
  cmd->add_option("--gates", args->gates,
                  "Gates file (JSON, see docs/gates.md; default: the built-in gates, or with --plugin the gates "
                  "of each plugin's claimed order and symplectic flag)")
      ->check(CLI::ExistingFile);
  add_plugin_option(*cmd, args->plugins);
  cmd->add_option("--junit", args->junit, "Also write the verdicts as JUnit XML to this file");
  cmd->add_option("--only", args->only, "Run only the gates whose name contains this text (repeatable)");
  cmd->add_flag("--list", args->list, "List the gates (with the theory behind each bound) without running them");
  cmd->add_option("--jobs,-j", args->jobs, "Runs in parallel (default: all cores)");
  cmd->add_option("--format", args->format, "Print the table as csv, md (default) or json")
      ->check(CLI::IsMember({"csv", "md", "json"}));
  args->cache.add_options(*cmd);
  cmd->callback([&inv, args] {
    inv.interrupted_outcome = "no verdicts written";
    inv.action = [&inv, args] { return run(*args, inv.stop); };
  });
}

}  // namespace odeval::cli

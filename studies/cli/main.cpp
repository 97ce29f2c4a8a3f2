// odeval: how wrong is my integrator, and at what dt?
#include "common.hpp"
#include "signals.hpp"

#include <odeval/gates/gates.hpp>
#include <odeval/problems/scene.hpp>
#include <odeval/reference/reference.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace {

// What main says and returns when a signal stopped the command (exit status
// 128 + N, as a shell reports a program killed by signal N).
int interrupted(const odeval::cli::SignalWatcher& signals, const std::string& command,
                std::chrono::steady_clock::time_point started, const std::string& outcome) {
  using std::chrono::duration;
  const auto now = std::chrono::steady_clock::now();
  const int s = signals.received() != 0 ? signals.received() : SIGINT;  // Interrupted without a signal: a bug
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << "odeval " << command << ": interrupted (" << odeval::cli::signal_name(s)
       << ") after " << duration<double>(signals.received_at() - started).count() << " s (stopped "
       << std::setprecision(2) << duration<double>(now - signals.received_at()).count() << " s later); " << outcome
       << "\n";
  std::cerr << text.str();
  return 128 + s;
}

// The options given to the chosen subcommand, by name, with their values as
// typed: what decides the run's sweep (run_record.hpp).
std::map<std::string, std::vector<std::string>> given_options(const CLI::App& command) {
  std::map<std::string, std::vector<std::string>> out;
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() == 0) continue;
    const std::string name = option->get_name();
    out[name.empty() ? option->get_name(true) : name] = option->results();
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace odeval::cli;
  const auto started = std::chrono::steady_clock::now();
  const auto started_wall = std::chrono::system_clock::now();
  // First: the signal mask it sets is inherited by every thread started later.
  const SignalWatcher signals;
  CLI::App app{
      "odeval: validation suite for particle-dynamics integrators.\n"
      "Runs fixed-step integrators beside CVODE, GSL and closed forms on springs, falling bodies and "
      "orbits, and reports error against dt, observed orders, energy drift and stability."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "odeval 0.1.0");
  Invocation inv;
  inv.stop = signals.token();
  for (int i = 0; i < argc; ++i) inv.command_line += (i ? " " : "") + std::string(argv[i]);
  add_list(app, inv);
  add_export(app, inv);
  add_run(app, inv);
  add_crosscheck(app, inv);
  add_convergence(app, inv);
  add_drift(app, inv);
  add_stability(app, inv);
  add_workprecision(app, inv);
  add_advise(app, inv);
  add_study(app, inv);
  add_report(app, inv);
  add_merge(app, inv);
  add_gate(app, inv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  const CLI::App& subcommand = *app.get_subcommands().front();
  const std::string command = subcommand.get_name();
  inv.run = odeval::output::make_run_identity(command, inv.command_line, given_options(subcommand), started_wall);
  int status = kExitFailure;
  try {
    status = inv.action();
  } catch (const odeval::Interrupted& e) {
    // Thrown only on a stop request; the thrower may say what was kept.
    return interrupted(signals, command, started, e.outcome().empty() ? inv.interrupted_outcome : e.outcome());
  } catch (const UsageError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const odeval::SceneError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const odeval::gates::GateFileError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const odeval::output::OutputError& e) {
    std::cerr << "odeval: error: " << e.what() << "\n";
    return kExitOutput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "odeval: error: " << e.what() << "\n";
    return kExitFailure;
  }
  // A signal that came as the command finished: its outputs were written
  // whole (publish() publishes every table or none), but the caller asked it to
  // stop and is told so.
  if (signals.received() != 0) {
    return interrupted(signals, command, started, "the command had finished: its outputs are complete");
  }
  return status;
}

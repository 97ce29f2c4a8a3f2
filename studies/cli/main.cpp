// odeval: how wrong is my integrator, and at what dt?
#include "common.hpp"

#include <odeval/problems/scene.hpp>
#include <odeval/reference/reference.hpp>
#include <odeval/studies/gates.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace odeval::cli;
  CLI::App app{
      "odeval: validation suite for particle-dynamics integrators.\n"
      "Runs fixed-step integrators beside CVODE, GSL and closed forms on springs, falling bodies and "
      "orbits, and reports error against dt, observed orders, energy drift and stability."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "odeval 0.1.0");
  Invocation inv;
  for (int i = 0; i < argc; ++i) inv.command_line += (i ? " " : "") + std::string(argv[i]);
  add_list(app, inv);
  add_export(app, inv);
  add_run(app, inv);
  add_crosscheck(app, inv);
  add_convergence(app, inv);
  add_drift(app, inv);
  add_stability(app, inv);
  add_workprecision(app, inv);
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
  try {
    return inv.action();
  } catch (const UsageError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const odeval::SceneError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const odeval::GateFileError& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "odeval: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "odeval: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

// Gating an integrator that is not part of odeval: a user's own class,
// registered into the gate environment next to the built-ins, checked against
// the bounds of its own gates file (gates.json beside this source).
//
//   own_integrator [GATES_FILE] [--junit FILE]
//
// Exit status: 0 when every gate passes, 1 when any fails, 2 on bad arguments
// or a bad gates file (the message names the file and the place in it) or an
// unwritable JUnit folder.

#include <odeval/core/integrator.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/gates/gate_run.hpp>
#include <odeval/output/output.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

// Position Verlet (leapfrog, drift-kick-drift):
//   x_half = x + (h/2) v
//   v'     = v + h a(t + h/2, x_half, v)
//   x'     = x_half + (h/2) v'
// Order 2, symplectic and time-symmetric for position-only forces; on the
// harmonic oscillator it conserves p^2 (1 - (h w)^2 / 4) + w^2 q^2 and is
// stable for h w < 2. A velocity-dependent force is seen with the velocity
// at the start of the step, not at the midpoint: the kick is explicit and
// the scheme drops to order 1, so the traits say 2 and 1 (as velocity-verlet).
class PositionVerlet final : public odeval::Integrator {
 public:
  [[nodiscard]] odeval::IntegratorTraits traits() const override { return {"position-verlet", 2, 1, true}; }

  void step(const odeval::ParticleSystem& system, odeval::State& s, odeval::Real t, odeval::Real h) override {
    // Sized on the first step only, so later steps never allocate.
    if (a_.cols() != s.size()) a_.resize(3, s.size());
    s.x() += (h / 2) * s.v();
    // Through the base class, so that force evaluations are counted.
    accelerations(system, t + h / 2, s.x(), s.v(), a_);
    s.v() += h * a_;
    s.x() += (h / 2) * s.v();
  }

 private:
  odeval::Matrix3X a_;
};

void print_usage(std::ostream& out) {
  out << "usage: own_integrator [GATES_FILE] [--junit FILE]\n"
      << "  GATES_FILE   gates to run (default: " << OWN_INTEGRATOR_GATES << ")\n"
      << "  --junit FILE also write the verdicts as JUnit XML\n";
}

int usage_error(std::string_view problem) {
  std::cerr << "own_integrator: " << problem << "\n";
  print_usage(std::cerr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string gates_path = OWN_INTEGRATOR_GATES;
  std::string junit_path;
  bool have_gates = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      print_usage(std::cout);
      return 0;
    }
    if (arg == "--junit") {
      if (i + 1 == argc) return usage_error("--junit needs a file name");
      junit_path = argv[++i];
    } else if (arg.starts_with("-") || have_gates) {
      return usage_error("unexpected argument '" + std::string(arg) + "'");
    } else {
      gates_path = arg;
      have_gates = true;
    }
  }

  // The built-in problems and integrators, plus ours under the name the
  // gates file uses. The factory makes one fresh integrator per run.
  odeval::gates::GateEnvironment env = odeval::gates::builtin_gate_environment();
  env.integrators.push_back({"position-verlet", [] { return std::make_unique<PositionVerlet>(); }});

  odeval::gates::GateFile gates;
  try {
    gates = odeval::gates::read_gates(gates_path);
    odeval::gates::check_gates(gates, env);  // a bad file fails before anything runs
    // Likewise an unwritable JUnit file (its folder is created if need be).
    const std::filesystem::path junit_dir = std::filesystem::path(junit_path).parent_path();
    if (!junit_dir.empty()) odeval::output::prepare_output_dir(junit_dir);
  } catch (const std::runtime_error& e) {  // GateFileError, or the JUnit folder
    std::cerr << "own_integrator: " << e.what() << "\n";
    return 2;
  }

  odeval::execution::RunControl control;
  control.jobs = odeval::execution::default_jobs();
  const odeval::gates::GateReport report = odeval::gates::run_gates(gates, env, control);
  std::cout << odeval::output::to_markdown(report.table());
  if (!junit_path.empty()) odeval::output::write_atomically(junit_path, report.junit_xml());
  std::cerr << "own_integrator: " << report.results.size() - report.failures() << " of " << report.results.size()
            << " gates passed\n";
  return report.all_pass() ? 0 : 1;
}

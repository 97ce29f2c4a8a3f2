// odeval run: one trajectory as CSV, from an integrator or a reference.
#include "common.hpp"

#include <odeval/core/scalar_cast.hpp>
#include <odeval/execution/interrupt.hpp>
#include <odeval/problems/trajectory_csv.hpp>
#include <odeval/references/problem_reference.hpp>

#include <cmath>
#include <iostream>
#include <sstream>
#include <type_traits>

namespace odeval::cli {

using execution::builtin_integrator;
using execution::integrate_interruptibly;
using execution::IntegratorChoice;
using output::write_atomically;
using references::ProblemReference;
using references::ReferenceRequest;
using references::solve_problem_reference;
using runs::integration_memory;
using runs::MemoryEstimate;
using runs::Precision;
using runs::reference_memory;

namespace {

// The integrator's trajectory in scalar S from the problem rounded to S
// (scalar_cast; none for double), each written state converted to double and
// its energy evaluated in double, as the studies measure a float run
// (docs/precision.md).
template <class S>
IntegrationOutcome integrate_rows(const Problem& p, const BasicParticleSystem<S>& system,
                                  BasicIntegrator<S>& integrator, double dt, std::int64_t steps, long every,
                                  const std::stop_token& stop, std::string& csv) {
  BasicState<S> s = [&]() -> BasicState<S> {
    if constexpr (std::is_same_v<S, Real>) {
      return p.initial;
    } else {
      return scalar_cast<S>(p.initial);
    }
  }();
  State here(p.initial.size());
  return integrate_interruptibly(stop, system, integrator, s, p.t0, dt, steps,
                                 [&](std::int64_t k, Real t, const BasicState<S>& st) {
                                   if (k % every != 0) return true;
                                   if constexpr (std::is_same_v<S, Real>) {
                                     append_trajectory_csv_row(csv, t, st, p.system.energy(st, t));
                                   } else {
                                     here.data() = st.data().template cast<Real>();
                                     append_trajectory_csv_row(csv, t, here, p.system.energy(here, t));
                                   }
                                   return true;
                                 });
}

struct RunArgs {
  Selection selection;
  std::string integrator;
  std::vector<std::string> plugin;  // at most one
  double dt = 0;
  std::optional<double> t_end;  // none: the problem's span
  std::string out;
  long every = 1;
  std::string precision = "double";
};

bool is_reference(const std::string& name) {
  if (name == "closed-form") return true;
  for (const auto& e : reference_catalog()) {
    if (e.name == name) return true;
  }
  return false;
}

int run(const RunArgs& a, const std::stop_token& stop) {
  if (a.selection.problems.size() + a.selection.scenes.size() != 1) {
    throw UsageError("run: expected exactly one --problem or --scene");
  }
  if (a.integrator.empty() == a.plugin.empty() || a.plugin.size() > 1) {
    throw UsageError("run: expected exactly one --integrator or --plugin");
  }
  require_positive("--dt", a.dt);
  if (a.every < 1) throw UsageError("--every: expected an integer >= 1, got " + std::to_string(a.every));
  const std::vector<Precision> precisions = runs::parse_precisions(a.precision);
  if (precisions.size() != 1) {
    throw UsageError("--precision both: run writes one trajectory; expected double or float (run it once with each)");
  }
  const bool in_float = precisions.front() == Precision::float_precision;
  const Problem p = a.selection.load_problems().front();
  const double t_end = a.t_end.value_or(p.run.t_end);
  require_positive("--t-end", t_end - p.t0);
  const StepPlan plan = plan_steps(p.t0, t_end, a.dt);
  const std::int64_t steps = plan.steps;
  if (steps < 1) throw UsageError("--dt: " + std::to_string(a.dt) + " is longer than the time span");
  const bool reference = !a.integrator.empty() && is_reference(a.integrator);
  if (reference && in_float) {
    throw UsageError("--precision float: " + a.integrator +
                     " is a reference, computed in double or long double; expected an integrator");
  }
  {
    // Every written row is kept as CSV text until the end (and a reference
    // keeps its states at every output time as well).
    const double rows = static_cast<double>(steps / a.every) + 1;
    MemoryEstimate memory = reference ? reference_memory(p, a.integrator, static_cast<std::size_t>(rows), false)
                                      : integration_memory(p, a.integrator);
    const double row_bytes = 2 * (2 + 6 * static_cast<double>(p.system.size())) * 25;  // text, string growth
    std::ostringstream rows_text;
    rows_text.precision(3);
    rows_text << rows;
    memory.add("trajectory CSV, " + rows_text.str() + " rows", rows * row_bytes);
    std::ostringstream input;
    input.precision(6);
    input << "--dt " << a.dt << " (" << static_cast<double>(steps) << " steps";
    if (a.every > 1) input << ", every " << a.every << "th written";
    input << ")";
    refuse_if_too_large("run", memory, size_inputs(a.selection, {p}, input.str()));
  }
  if (plan.miss != 0) {
    std::cerr << "odeval run: --dt " << a.dt << " does not divide the span " << t_end - p.t0 << ": the last of "
              << steps << " steps ends at t = " << plan.end << ", " << std::abs(plan.miss)
              << (plan.miss > 0 ? " past " : " short of ") << "t = " << t_end << "\n";
  }
  std::string csv = trajectory_csv_header(p.system.size());
  if (reference) {
    std::vector<Real> times;
    for (std::int64_t k = a.every; k <= steps; k += a.every) times.push_back(p.t0 + static_cast<Real>(k) * a.dt);
    const ProblemReference ref = solve_problem_reference(p, times, ReferenceRequest{.name = a.integrator}, stop);
    if (!ref.ok()) throw std::runtime_error(ref.failure);
    append_trajectory_csv_row(csv, p.t0, p.initial, p.system.energy(p.initial, p.t0));
    for (std::size_t k = 0; k < times.size(); ++k) {
      append_trajectory_csv_row(csv, times[k], ref.states[k], p.system.energy(ref.states[k], times[k]));
    }
    std::cerr << "odeval run: " << ref.name << " (" << ref.settings << "), " << ref.statistics.steps << " steps, "
              << ref.statistics.rhs_evaluations << " RHS evaluations\n";
  } else {
    IntegratorChoice choice;
    if (!a.plugin.empty()) {
      choice = load_plugins(a.plugin).front();
    } else {
      try {
        choice = builtin_integrator(a.integrator);
      } catch (const std::invalid_argument& e) {
        throw UsageError("--integrator: " + std::string(e.what()) + ", or a reference: closed-form, " +
                         reference_names());
      }
    }
    IntegrationOutcome outcome;
    if (in_float) {
      runs::require_precisions(precisions, {p}, {choice});
      const BasicParticleSystem<float> system = scalar_cast<float>(p.system);
      auto integrator = choice.make_float();
      outcome = integrate_rows<float>(p, system, *integrator, a.dt, steps, a.every, stop, csv);
    } else {
      auto integrator = choice.make();
      outcome = integrate_rows<Real>(p, p.system, *integrator, a.dt, steps, a.every, stop, csv);
    }
    if (!outcome.failure.empty()) {
      std::cerr << "odeval run: " << outcome.failure << "; the trajectory stops at t = " << outcome.time << "\n";
    } else if (outcome.diverged) {
      std::cerr << "odeval run: " << choice.name << " diverged at t = " << outcome.time
                << " (non-finite state); the trajectory stops there\n";
    }
  }
  if (a.out.empty() || a.out == "-") {
    std::cout << csv;
  } else {
    write_atomically(a.out, csv);
  }
  return 0;
}

}  // namespace

void add_run(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Integrate one problem or scene and write its trajectory as CSV");
  args->selection.add_options(*cmd, false);
  cmd->add_option("--integrator,-i", args->integrator,
                  "Integrator, or a reference (closed-form, cvode-adams, gsl-rk8pd, ...)");
  add_plugin_option(*cmd, args->plugin);
  cmd->add_option("--dt", args->dt, "Step size (references: the output spacing)")->required();
  cmd->add_option("--t-end", args->t_end, "End time (default: the problem's span)");
  cmd->add_option("--out,-o", args->out, "CSV file (default: stdout)");
  cmd->add_option("--every", args->every, "Write every K-th step")->capture_default_str();
  cmd->add_option("--precision", args->precision,
                  "Scalar the integrator steps in: double, or float (the explicit methods and xpbd; the problem "
                  "rounded to float, each written state converted to double); both is refused: one trajectory")
      ->check(CLI::IsMember({"double", "float", "both"}))
      ->capture_default_str();
  cmd->callback([&inv, args] {
    inv.interrupted_outcome = "no trajectory written";
    inv.action = [&inv, args] { return run(*args, inv.stop); };
  });
}

}  // namespace odeval::cli

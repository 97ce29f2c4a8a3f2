// odeval advise: the largest dt each integrator can take for an error target,
// verified by a run at that dt, and what it costs.
#include "common.hpp"

#include <odeval/runs/advice.hpp>
#include <odeval/runs/manifest.hpp>

namespace odeval::cli {

using output::prepare_output_dir;
using output::Table;
using runs::AdviceResult;
using runs::AdviceSettings;
using runs::describe_references;
using runs::make_manifest;
using runs::parse_advice_target;
using runs::run_advice;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  std::string target;
  double t_end = 0;
  std::int64_t max_steps = AdviceSettings{}.max_steps;
};

int run(const Args& a, const std::string& command_line) {
  AdviceSettings s;
  s.target = parse_advice_target(a.target);
  if (a.t_end != 0) s.t_end = a.t_end;
  if (a.max_steps < 1) throw UsageError("--max-steps: expected at least 1, got " + std::to_string(a.max_steps));
  s.max_steps = a.max_steps;
  StudyInputs in = load_study_inputs(a.selection, a.control, {"spring", "kepler-eccentric", "cloth"});
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  const AdviceResult r = run_advice(in.problems, in.integrators, s, in.control);
  const Table advice = r.table(), points = r.points_table();
  nlohmann::json manifest = make_manifest(in.problems, in.integrators, command_line);
  manifest["advice_target"] = s.target.text();
  manifest["references_used"] = describe_references(r.references);
  report_reference_work("advise", *in.control.references, &manifest);
  publish(a.control, {&advice, &points}, advice, manifest);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_advise(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "advise",
      "The largest dt each integrator can take for an error target, verified at that dt, and its cost in force "
      "evaluations (default problems: spring, kepler-eccentric, cloth). `odeval report DIR` plots it.");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_option("--target", args->target,
                  "KIND=VALUE: position=E (max error / L over the output times), position-m=E (metres), "
                  "velocity=E (/ V), velocity-mps=E (m/s), energy=E (max |E + W - E0| / E_s over the span)")
      ->required();
  cmd->add_option("--t-end", args->t_end,
                  "End of the span (default: the problem's convergence span; for energy, its drift span)");
  cmd->add_option("--max-steps", args->max_steps, "The finest dt tried takes at most this many steps over the span")
      ->capture_default_str();
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

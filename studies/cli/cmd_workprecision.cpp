// odeval workprecision: error against force evaluations and wall time.
#include "common.hpp"

#include <odeval/runs/manifest.hpp>
#include <odeval/runs/workprecision.hpp>

namespace odeval::cli {

using execution::RunControl;
using output::prepare_output_dir;
using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::describe_references;
using runs::make_manifest;
using runs::run_convergence;
using runs::run_workprecision;
using runs::WorkPrecisionResult;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
};

int run(const Args& a, const std::string& command_line) {
  StudyInputs in = load_study_inputs(a.selection, a.control, {"spring", "kepler-eccentric"});
  const auto& problems = in.problems;
  const auto& integrators = in.integrators;
  const RunControl& rc = in.control;
  refuse_if_too_large("workprecision", convergence_memory(problems, integrators, {}, rc.jobs),
                      size_inputs(a.selection, problems));
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  const ConvergenceResult conv = run_convergence(problems, integrators, {}, rc);
  const WorkPrecisionResult r = run_workprecision(problems, conv, {}, rc);
  nlohmann::json manifest = make_manifest(problems, integrators, command_line);
  manifest["references_used"] = describe_references(conv.references);
  report_reference_work("workprecision", *rc.references, &manifest);
  publish(a.control, {&r.table}, r.table, manifest);
  return r.complete && conv.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_workprecision(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("workprecision",
                                 "Error against force evaluations and wall time, integrators and references together");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

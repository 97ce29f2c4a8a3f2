// odeval convergence: error against dt and observed orders.
#include "common.hpp"

#include <odeval/runs/convergence.hpp>
#include <odeval/runs/manifest.hpp>

#include <iostream>
#include <sstream>

namespace odeval::cli {

using execution::RunControl;
using output::prepare_output_dir;
using output::Table;
using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::describe_references;
using runs::make_manifest;
using runs::run_convergence;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  std::string reference;
  std::optional<double> reference_tolerance;
  std::vector<double> dts;
  double dt_max = 0;
  int levels = 0;
  double t_end = 0;
};

int run(const Args& a, const std::string& command_line) {
  ConvergenceSettings s;
  s.reference = a.reference;
  if (a.reference_tolerance) {
    require_positive("--reference-tolerance", *a.reference_tolerance);
    s.reference_tolerance = *a.reference_tolerance;
  }
  s.dts = a.dts;
  if (a.dt_max != 0) s.dt_max = a.dt_max;
  if (a.levels != 0) s.levels = a.levels;
  if (a.t_end != 0) s.t_end = a.t_end;
  StudyInputs in = load_study_inputs(a.selection, a.control);
  const auto& problems = in.problems;
  const auto& integrators = in.integrators;
  const RunControl& rc = in.control;
  std::ostringstream t_end;
  if (a.t_end != 0) t_end << "--t-end " << a.t_end;
  refuse_if_too_large("convergence", convergence_memory(problems, integrators, s, rc.jobs),
                      size_inputs(a.selection, problems, t_end.str()));
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  const ConvergenceResult r = run_convergence(problems, integrators, s, rc);
  const Table points = r.points_table(), fits = r.fits_table();
  nlohmann::json manifest = make_manifest(problems, integrators, command_line);
  manifest["references_used"] = describe_references(r.references);
  report_reference_work("convergence", *rc.references, &manifest);
  publish(a.control, {&points, &fits}, fits, manifest);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_convergence(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("convergence", "Global error against dt, and the observed order of each integrator");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_option("--reference,-r", args->reference,
                  "Reference: closed-form, cvode-adams, cvode-bdf, gsl-rk8pd, ... (default: per problem)");
  cmd->add_option("--reference-tolerance", args->reference_tolerance,
                  "rtol = atol (x L, V) of a numerical reference (default: the reference's own)");
  auto* dt = cmd->add_option("--dt", args->dts, "Explicit dt ladder, coarse to fine");
  auto* dt_max = cmd->add_option("--dt-max", args->dt_max, "Coarsest dt of a halving ladder");
  cmd->add_option("--levels", args->levels, "Number of dt in the halving ladder")->needs(dt_max);
  dt->excludes(dt_max);
  cmd->add_option("--t-end", args->t_end, "End of the span (default: the problem's)");
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

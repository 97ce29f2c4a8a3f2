// odeval drift: energy error over long runs, and its class.
#include "common.hpp"

#include <odeval/runs/drift.hpp>
#include <odeval/runs/manifest.hpp>

namespace odeval::cli {

using execution::RunControl;
using output::prepare_output_dir;
using output::Table;
using runs::describe_references;
using runs::drift_memory;
using runs::DriftResult;
using runs::DriftSettings;
using runs::make_manifest;
using runs::run_drift;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  std::vector<double> dts;
  double periods = 0;
  double t_end = 0;
  std::string reference;
  std::optional<double> reference_tolerance;
};

int run(const Args& a, const std::string& command_line) {
  DriftSettings s;
  s.dts = a.dts;
  s.reference = a.reference;
  if (a.reference_tolerance) {
    require_positive("--reference-tolerance", *a.reference_tolerance);
    s.reference_tolerance = *a.reference_tolerance;
  }
  for (double dt : a.dts) require_positive("--dt", dt);
  if (a.periods != 0) {
    require_positive("--periods", a.periods);
    s.periods = a.periods;
  }
  if (a.t_end != 0) {
    require_positive("--t-end", a.t_end);
    s.t_end = a.t_end;
  }
  StudyInputs in = load_study_inputs(a.selection, a.control);
  const auto& problems = in.problems;
  const auto& integrators = in.integrators;
  const RunControl& rc = in.control;
  refuse_if_too_large("drift", drift_memory(problems, integrators, s, rc.jobs), size_inputs(a.selection, problems));
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  const DriftResult r = run_drift(problems, integrators, s, rc);
  const Table summary = r.summary_table(), series = r.series_table();
  nlohmann::json manifest = make_manifest(problems, integrators, command_line);
  manifest["references_used"] = describe_references(r.references);
  report_reference_work("drift", *rc.references, &manifest);
  publish(a.control, {&summary, &series}, summary, manifest);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_drift(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("drift", "Energy error over long runs: bounded, secular, exponential or diverged");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_option("--dt", args->dts, "Step sizes (default: the problem's drift dt)");
  auto* periods = cmd->add_option("--periods", args->periods, "Span in periods (time scales)");
  cmd->add_option("--t-end", args->t_end, "Span end time")->excludes(periods);
  cmd->add_option("--reference,-r", args->reference,
                  "Reference of the position errors: closed-form, rkf78-long-double, gsl-rk8pd, ... (default: per "
                  "problem)");
  cmd->add_option("--reference-tolerance", args->reference_tolerance,
                  "rtol = atol (x L, V) of a numerical reference (default: the reference's own)");
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

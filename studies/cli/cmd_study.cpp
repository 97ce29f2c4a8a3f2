// odeval study: the default main job. Convergence, drift, stability and
// work-precision on the built-in catalog, then the report.
#include "common.hpp"

#include <odeval/runs/animation_frames.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/manifest.hpp>
#include <odeval/runs/stability.hpp>
#include <odeval/runs/trajectories.hpp>
#include <odeval/runs/workprecision.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace odeval::cli {

using execution::RunControl;
using output::prepare_output_dir;
using output::Table;
using output::to_markdown;
using runs::animation_tables;
using runs::AnimationTables;
using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::describe_references;
using runs::drift_memory;
using runs::DriftResult;
using runs::make_manifest;
using runs::MemoryEstimate;
using runs::run_convergence;
using runs::run_drift;
using runs::run_stability;
using runs::run_workprecision;
using runs::stability_memory;
using runs::StabilityResult;
using runs::StabilitySettings;
using runs::trajectories_memory;
using runs::trajectories_table;
using runs::WorkPrecisionResult;
using runs::WorkPrecisionSettings;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  bool no_report = false;
};

std::vector<Problem> subset(const std::vector<Problem>& all, const std::vector<std::string>& names) {
  std::vector<Problem> out;
  for (const auto& p : all) {
    for (const auto& n : names) {
      if (p.name == n) out.push_back(p);
    }
  }
  return out;
}

int run(const Args& a, const std::string& command_line) {
  const auto start = std::chrono::steady_clock::now();
  StudyInputs in = load_study_inputs(a.selection, a.control);
  const auto& problems = in.problems;
  const auto& integrators = in.integrators;
  const RunControl& rc = in.control;
  // The phases' peaks added up (the convergence references are kept to the
  // end, the others freed between phases: an upper estimate).
  MemoryEstimate memory = convergence_memory(problems, integrators, {}, rc.jobs);
  memory.add(drift_memory(problems, integrators, {}, rc.jobs));
  memory.add(stability_memory(problems, integrators, rc.jobs));
  memory.add(trajectories_memory(subset(problems, {"cloth"}), integrators, 3));
  refuse_if_too_large("study", memory, size_inputs(a.selection, problems));
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  nlohmann::json manifest = make_manifest(problems, integrators, command_line);

  // Each phase's wall time, for the manifest and the closing line: where a
  // study's time goes.
  nlohmann::json phases = nlohmann::json::object();
  auto mark = std::chrono::steady_clock::now();
  const auto phase_done = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    phases[name] = std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  const ConvergenceResult conv = run_convergence(problems, integrators, {}, rc);
  phase_done("convergence");
  const DriftResult drift = run_drift(problems, integrators, {}, rc);
  phase_done("drift");
  // Stability and work-precision on the problems where they say most. On
  // the stiff problems the implicit methods run at the frame time only (their
  // bisection costs minutes; `odeval stability` runs it).
  const auto stab_problems = subset(problems, {"spring", "spring-damped-under", "kepler-circular", "kepler-eccentric",
                                               "cloth", "cloth-stiff", "spring-stiff-chain"});
  StabilitySettings stab_settings;
  stab_settings.bisect_implicit_on_stiff = false;
  const StabilityResult stab = run_stability(stab_problems, integrators, stab_settings, rc);
  phase_done("stability");
  // Work-precision reuses the convergence runs; the references are swept
  // over their tolerances on three problems (cloth-stiff: BDF only).
  WorkPrecisionSettings wps;
  wps.reference_problems = {"spring", "kepler-eccentric", "cloth-stiff"};
  const WorkPrecisionResult wp = run_workprecision(problems, conv, wps, rc);
  phase_done("workprecision");

  const Table traj = trajectories_table(
      subset(problems, {"spring", "kepler-eccentric", "kepler-circular", "figure-eight"}), integrators, 150, rc);
  // Three frames of the cloth, in a table of its own: its hundreds of
  // particles would widen every other trajectory's rows.
  const std::vector<Problem> cloth = subset(problems, {"cloth"});
  const bool has_cloth = !cloth.empty();
  const Table frames = has_cloth ? trajectories_table(cloth, integrators, 3, rc, "cloth_frames") : Table{};
  // The report's animations: positions at 30 instants, the cloths apart (as above).
  std::vector<AnimationTables> animations;
  for (const auto& [name, which] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"animation_frames", {"rope", "figure-eight", "outer-solar-system", "kepler-eccentric"}},
           {"animation_cloth", {"cloth"}},
           {"animation_cloth_stiff", {"cloth-stiff"}}}) {
    animations.push_back(animation_tables(subset(problems, which), integrators, 30, rc, name));
  }
  phase_done("trajectories");

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest["wall_seconds"] = wall;
  manifest["phase_seconds"] = phases;
  manifest["references_used"] = describe_references(conv.references);
  manifest["drift_references_used"] = describe_references(drift.references);
  const Table points = conv.points_table(), fits = conv.fits_table(), dsum = drift.summary_table(),
              dser = drift.series_table(), st = stab.table();
  std::vector<const Table*> tables = {&points, &fits, &dsum, &dser, &st, &wp.table, &traj};
  if (has_cloth) tables.push_back(&frames);
  for (const auto& a : animations) {
    if (!a.frames.rows.empty()) tables.insert(tables.end(), {&a.frames, &a.springs});
  }
  report_reference_work("study", *rc.references, &manifest);
  publish(a.control, tables, fits, manifest);
  if (a.control.format.empty()) std::cout << to_markdown(dsum) << "\n" << to_markdown(st) << "\n";
  std::cerr << "odeval study: " << conv.cases.size() << " convergence, " << drift.cases.size() << " drift, "
            << stab.cases.size() << " stability cases in " << wall << " s (";
  const char* separator = "";
  for (const auto& [name, seconds] : phases.items()) {
    std::cerr << separator << name << " " << std::fixed << std::setprecision(1) << seconds.get<double>() << " s";
    separator = ", ";
  }
  std::cerr.unsetf(std::ios::floatfield);
  std::cerr << std::setprecision(6) << "); tables in " << a.control.out << "/\n";
  bool report_built = false;
  try {
    report_built = !a.no_report && build_report(a.control.out, a.control.stop);
  } catch (const Interrupted&) {
    throw Interrupted("the tables in " + a.control.out + "/ are complete; the report was not finished");
  }
  if (report_built) std::cerr << "odeval study: report in " << a.control.out << "/report/index.html\n";
  return conv.complete() && drift.complete() && wp.complete ? 0 : kExitIncomplete;
}

}  // namespace

void add_study(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("study", "The default study: convergence, drift, stability, work-precision, report");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_flag("--no-report", args->no_report, "Write the tables only");
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

// odeval study: the default main job. Convergence, drift, stability and
// work-precision on the built-in catalog, then the report.
#include "study_command.hpp"

#include <odeval/execution/progress.hpp>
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

using output::to_markdown;
using runs::animation_tables;
using runs::AnimationTables;
using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::describe_references;
using runs::drift_memory;
using runs::DriftResult;
using runs::DriftSettings;
using runs::FloatSubset;
using runs::Precision;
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

struct Options {
  bool no_report = false;
};

void add_options(CLI::App& cmd, Options& o) { cmd.add_flag("--no-report", o.no_report, "Write the tables only"); }

// What game engines run, beside the double study: the course's two
// integrators, velocity Verlet and rk4 in float on an oscillator, an orbit
// and a cloth (docs/precision.md).
const FloatSubset kFloatCases{.problems = {"spring", "kepler-eccentric", "cloth"},
                              .integrators = {"explicit-euler", "symplectic-euler", "velocity-verlet", "rk4"}};

ConvergenceSettings convergence_settings() {
  ConvergenceSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  s.float_subset = kFloatCases;
  return s;
}

DriftSettings drift_settings() {
  DriftSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  s.float_subset = kFloatCases;
  return s;
}

std::vector<Problem> subset(const std::vector<Problem>& all, const std::vector<std::string>& names) {
  std::vector<Problem> out;
  for (const auto& p : all) {
    for (const auto& n : names) {
      if (p.name == n) out.push_back(p);
    }
  }
  return out;
}

// The phases' peaks added up (the convergence references are kept to the
// end, the others freed between phases: an upper estimate).
StudySize size(const Options&, const StudyInputs& in) {
  MemoryEstimate memory = convergence_memory(in.problems, in.integrators, convergence_settings(), in.control.jobs);
  memory.add(drift_memory(in.problems, in.integrators, drift_settings(), in.control.jobs));
  memory.add(stability_memory(in.problems, in.integrators, in.control.jobs));
  memory.add(trajectories_memory(subset(in.problems, {"cloth"}), in.integrators, 3));
  return {.estimate = memory};
}

int run(const Options& o, StudyRun& study) {
  const auto& problems = study.problems();
  const auto& integrators = study.integrators();
  const RunControl& rc = study.control();
  const Control& options = study.options();

  // Each phase's wall time, for the manifest and the closing line: where a
  // study's time goes.
  nlohmann::json phases = nlohmann::json::object();
  auto mark = std::chrono::steady_clock::now();
  const auto phase_done = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    phases[name] = std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  const ConvergenceResult conv = run_convergence(problems, integrators, convergence_settings(), rc);
  phase_done("convergence");
  const DriftResult drift = run_drift(problems, integrators, drift_settings(), rc);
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
  const WorkPrecisionResult wp = run_workprecision(
      problems, conv, WorkPrecisionSettings{.reference_problems = {"spring", "kepler-eccentric", "cloth-stiff"}}, rc);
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

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - options.started).count();
  study.manifest["wall_seconds"] = wall;
  study.manifest["phase_seconds"] = phases;
  study.manifest["drift_references_used"] = describe_references(drift.references);
  const Table points = conv.points_table(), fits = conv.fits_table(), dsum = drift.summary_table(),
              dser = drift.series_table(), st = stab.table();
  std::vector<const Table*> tables = {&points, &fits, &dsum, &dser, &st, &wp.table, &traj};
  if (has_cloth) tables.push_back(&frames);
  for (const auto& animation : animations) {
    if (!animation.frames.rows.empty()) tables.insert(tables.end(), {&animation.frames, &animation.springs});
  }
  study.publish(tables, fits, conv.references);
  if (options.format.empty()) std::cout << to_markdown(dsum) << "\n" << to_markdown(st) << "\n";
  std::cerr << "odeval study: " << conv.cases.size() << " convergence, " << drift.cases.size() << " drift, "
            << stab.cases.size() << " stability cases in " << wall << " s (";
  const char* separator = "";
  for (const auto& [name, seconds] : phases.items()) {
    std::cerr << separator << name << " " << std::fixed << std::setprecision(1) << seconds.get<double>() << " s";
    separator = ", ";
  }
  std::cerr.unsetf(std::ios::floatfield);
  std::cerr << std::setprecision(6) << "); tables in " << options.out << "/\n";
  bool report_built = false;
  try {
    report_built = !o.no_report &&
                   build_report(options.out, options.stop, !options.quiet && execution::Progress::stderr_is_terminal());
  } catch (const Interrupted&) {
    throw Interrupted("the tables in " + options.out + "/ are complete; the report was not finished");
  }
  if (report_built) std::cerr << "odeval study: report in " << options.out << "/report/index.html\n";
  return conv.complete() && drift.complete() && wp.complete ? 0 : kExitIncomplete;
}

}  // namespace

void add_study(CLI::App& app, Invocation& inv) {
  add_study_command(
      app, inv,
      StudyCommand<Options>{
          .about = {.name = "study",
                    .description = "The default study: convergence, drift, stability, work-precision, report"},
          .add_options = add_options,
          .size = size,
          .run = run});
}

}  // namespace odeval::cli

// odeval workprecision: error against force evaluations and wall time.
#include "study_command.hpp"

#include <odeval/runs/workprecision.hpp>

namespace odeval::cli {

using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::run_convergence;
using runs::run_workprecision;
using runs::WorkPrecisionResult;
using runs::WorkPrecisionSettings;

namespace {

struct Options {
  std::string precision = "double";
};

void add_options(CLI::App& cmd, Options& o) { add_precision_option(cmd, o.precision); }

// The study's defaults but for the scalars its convergence runs step in:
// a float case's points are rows of their own.
ConvergenceSettings settings(const Options& o) {
  ConvergenceSettings s;
  s.precisions = runs::parse_precisions(o.precision);
  return s;
}

StudySize size(const ConvergenceSettings& s, const StudyInputs& in) {
  return {.estimate = convergence_memory(in.problems, in.integrators, s, in.control.jobs)};
}

int run(const ConvergenceSettings& s, StudyRun& study) {
  const ConvergenceResult conv = run_convergence(study.problems(), study.integrators(), s, study.control());
  const WorkPrecisionResult r = run_workprecision(study.problems(), conv, WorkPrecisionSettings{}, study.control());
  study.manifest["precisions"] = runs::precisions_json(s.precisions);
  study.publish({&r.table}, r.table, conv.references);
  return r.complete && conv.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_workprecision(CLI::App& app, Invocation& inv) {
  add_study_command(
      app, inv,
      StudyCommand<Options, ConvergenceSettings>{
          .about = {.name = "workprecision",
                    .description = "Error against force evaluations and wall time, integrators and references together",
                    .default_problems = {"spring", "kepler-eccentric"}},
          .add_options = add_options,
          .settings = settings,
          .size = size,
          .run = run});
}

}  // namespace odeval::cli

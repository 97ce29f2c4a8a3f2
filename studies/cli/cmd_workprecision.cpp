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

struct Options {};  // the study's defaults: no options of its own

StudySize size(const Options&, const StudyInputs& in) {
  return {.estimate = convergence_memory(in.problems, in.integrators, ConvergenceSettings{}, in.control.jobs)};
}

int run(const Options&, StudyRun& study) {
  const ConvergenceResult conv =
      run_convergence(study.problems(), study.integrators(), ConvergenceSettings{}, study.control());
  const WorkPrecisionResult r = run_workprecision(study.problems(), conv, WorkPrecisionSettings{}, study.control());
  study.publish({&r.table}, r.table, conv.references);
  return r.complete && conv.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_workprecision(CLI::App& app, Invocation& inv) {
  add_study_command(
      app, inv,
      StudyCommand<Options>{
          .about = {.name = "workprecision",
                    .description = "Error against force evaluations and wall time, integrators and references together",
                    .default_problems = {"spring", "kepler-eccentric"}},
          .size = size,
          .run = run});
}

}  // namespace odeval::cli

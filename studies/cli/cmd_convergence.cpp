// odeval convergence: error against dt and observed orders.
#include "study_command.hpp"

#include <odeval/runs/convergence.hpp>

#include <sstream>

namespace odeval::cli {

using runs::convergence_memory;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::run_convergence;

namespace {

struct Options {
  std::string reference;
  std::optional<double> reference_tolerance;
  std::vector<double> dts;  // checked with the ladder (convergence_ladder)
  std::optional<double> dt_max;
  std::optional<int> levels;
  std::optional<double> t_end;
  std::string precision = "double";
};

void add_options(CLI::App& cmd, Options& o) {
  cmd.add_option("--reference,-r", o.reference,
                 "Reference: closed-form, cvode-adams, cvode-bdf, gsl-rk8pd, ... (default: per problem)");
  cmd.add_option("--reference-tolerance", o.reference_tolerance,
                 "rtol = atol (x L, V) of a numerical reference (default: the reference's own)");
  auto* dt = cmd.add_option("--dt", o.dts, "Explicit dt ladder, coarse to fine");
  auto* dt_max = cmd.add_option("--dt-max", o.dt_max, "Coarsest dt of a halving ladder");
  cmd.add_option("--levels", o.levels, "Number of dt in the halving ladder")->needs(dt_max);
  dt->excludes(dt_max);
  cmd.add_option("--t-end", o.t_end, "End of the span (default: the problem's)");
  add_precision_option(cmd, o.precision);
}

ConvergenceSettings settings(const Options& o) {
  if (o.reference_tolerance) require_positive("--reference-tolerance", *o.reference_tolerance);
  // The ladder's dt are checked by name (--dt) in convergence_ladder; its
  // coarsest one is named here.
  if (o.dt_max) require_positive("--dt-max", *o.dt_max);
  ConvergenceSettings s;
  s.reference = o.reference;
  if (o.reference_tolerance) s.reference_tolerance = *o.reference_tolerance;
  s.dts = o.dts;
  s.dt_max = o.dt_max;
  s.levels = o.levels;
  s.t_end = o.t_end;
  s.precisions = runs::parse_precisions(o.precision);
  return s;
}

StudySize size(const ConvergenceSettings& s, const StudyInputs& in) {
  std::ostringstream t_end;
  if (s.t_end) t_end << "--t-end " << *s.t_end;
  return {.estimate = convergence_memory(in.problems, in.integrators, s, in.control.jobs), .inputs = t_end.str()};
}

int run(const ConvergenceSettings& s, StudyRun& study) {
  const ConvergenceResult r = run_convergence(study.problems(), study.integrators(), s, study.control());
  study.manifest["precisions"] = runs::precisions_json(s.precisions);
  const Table points = r.points_table(), fits = r.fits_table();
  study.publish({&points, &fits}, fits, r.references);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_convergence(CLI::App& app, Invocation& inv) {
  add_study_command(app, inv,
                    StudyCommand<Options, ConvergenceSettings>{
                        .about = {.name = "convergence",
                                  .description = "Global error against dt, and the observed order of each integrator"},
                        .add_options = add_options,
                        .settings = settings,
                        .size = size,
                        .run = run});
}

}  // namespace odeval::cli

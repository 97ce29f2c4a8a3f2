// odeval drift: energy error over long runs, and its class.
#include "study_command.hpp"

#include <odeval/runs/drift.hpp>

namespace odeval::cli {

using runs::drift_memory;
using runs::DriftResult;
using runs::DriftSettings;
using runs::run_drift;

namespace {

struct Options {
  std::vector<double> dts;  // checked with the span (run_drift)
  std::optional<double> periods;
  std::optional<double> t_end;
  std::string reference;
  std::optional<double> reference_tolerance;
  std::string precision = "double";
};

void add_options(CLI::App& cmd, Options& o) {
  cmd.add_option("--dt", o.dts, "Step sizes (default: the problem's drift dt)");
  auto* periods = cmd.add_option("--periods", o.periods, "Span in periods (time scales)");
  cmd.add_option("--t-end", o.t_end, "Span end time")->excludes(periods);
  cmd.add_option("--reference,-r", o.reference,
                 "Reference of the position errors: closed-form, rkf78-long-double, gsl-rk8pd, ... (default: per "
                 "problem)");
  cmd.add_option("--reference-tolerance", o.reference_tolerance,
                 "rtol = atol (x L, V) of a numerical reference (default: the reference's own)");
  add_precision_option(cmd, o.precision);
}

DriftSettings settings(const Options& o) {
  if (o.reference_tolerance) require_positive("--reference-tolerance", *o.reference_tolerance);
  if (o.periods) require_positive("--periods", *o.periods);
  if (o.t_end) require_positive("--t-end", *o.t_end);
  DriftSettings s{.dts = o.dts, .periods = o.periods, .t_end = o.t_end, .reference = o.reference};
  if (o.reference_tolerance) s.reference_tolerance = *o.reference_tolerance;
  s.precisions = runs::parse_precisions(o.precision);
  return s;
}

StudySize size(const DriftSettings& s, const StudyInputs& in) {
  return {.estimate = drift_memory(in.problems, in.integrators, s, in.control.jobs)};
}

int run(const DriftSettings& s, StudyRun& study) {
  const DriftResult r = run_drift(study.problems(), study.integrators(), s, study.control());
  study.manifest["precisions"] = runs::precisions_json(s.precisions);
  const Table summary = r.summary_table(), series = r.series_table();
  study.publish({&summary, &series}, summary, r.references);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_drift(CLI::App& app, Invocation& inv) {
  add_study_command(
      app, inv,
      StudyCommand<Options, DriftSettings>{
          .about = {.name = "drift",
                    .description = "Energy error over long runs: bounded, secular, exponential or diverged"},
          .add_options = add_options,
          .settings = settings,
          .size = size,
          .run = run});
}

}  // namespace odeval::cli

// odeval stability: the largest dt below which every dt is stable, its
// islands, beside the theoretical and linear limits.
#include "study_command.hpp"

#include <odeval/runs/stability.hpp>

namespace odeval::cli {

using runs::run_stability;
using runs::stability_memory;
using runs::StabilityResult;
using runs::StabilitySettings;

namespace {

struct Options {
  std::optional<double> periods;
  bool implicit_frame_time_only = false;
  std::string precision = "double";
};

void add_options(CLI::App& cmd, Options& o) {
  cmd.add_option("--periods", o.periods, "Span in periods (default: the problem's drift span)");
  cmd.add_flag("--implicit-frame-time-only", o.implicit_frame_time_only,
               "On stiff problems, run implicit methods at the frame time 1/60 s only (no bisection)");
  add_precision_option(cmd, o.precision);
}

StabilitySettings settings(const Options& o) {
  if (o.periods) require_positive("--periods", *o.periods);
  return {.periods = o.periods,
          .bisect_implicit_on_stiff = !o.implicit_frame_time_only,
          .precisions = runs::parse_precisions(o.precision)};
}

StudySize size(const StabilitySettings&, const StudyInputs& in) {
  return {.estimate = stability_memory(in.problems, in.integrators, in.control.jobs)};
}

int run(const StabilitySettings& s, StudyRun& study) {
  const StabilityResult r = run_stability(study.problems(), study.integrators(), s, study.control());
  study.manifest["precisions"] = runs::precisions_json(s.precisions);
  const Table t = r.table();
  study.publish({&t}, t);
  return 0;
}

}  // namespace

void add_stability(CLI::App& app, Invocation& inv) {
  add_study_command(app, inv,
                    StudyCommand<Options, StabilitySettings>{
                        .about = {.name = "stability",
                                  .description = "Largest dt below which every dt is stable (bisection, then a 1% grid "
                                                 "below), islands of stability above it, beside the theoretical and "
                                                 "linear limits",
                                  .default_problems = {"spring", "kepler-circular", "kepler-eccentric", "cloth"},
                                  .references = false},
                        .add_options = add_options,
                        .settings = settings,
                        .size = size,
                        .run = run});
}

}  // namespace odeval::cli

// odeval advise: the largest dt each integrator can take for an error target,
// verified by a run at that dt, and what it costs.
#include "study_command.hpp"

#include <odeval/runs/advice.hpp>

namespace odeval::cli {

using runs::AdviceResult;
using runs::AdviceSettings;
using runs::parse_advice_target;
using runs::run_advice;

namespace {

struct Options {
  std::string target;
  std::optional<double> t_end;  // checked with the span (run_advice)
  std::int64_t max_steps = AdviceSettings{}.max_steps;
  std::string precision = "double";
};

void add_options(CLI::App& cmd, Options& o) {
  cmd.add_option("--target", o.target,
                 "KIND=VALUE: position=E (max error / L over the output times), position-m=E (metres), "
                 "velocity=E (/ V), velocity-mps=E (m/s), energy=E (max |E + W - E0| / E_s over the span)")
      ->required();
  cmd.add_option("--t-end", o.t_end,
                 "End of the span (default: the problem's convergence span; for energy, its drift span)");
  cmd.add_option("--max-steps", o.max_steps, "The finest dt tried takes at most this many steps over the span")
      ->capture_default_str();
  add_precision_option(cmd, o.precision);
}

AdviceSettings settings(const Options& o) {
  AdviceSettings s{.target = parse_advice_target(o.target), .t_end = o.t_end};
  if (o.max_steps < 1) throw UsageError("--max-steps: expected at least 1, got " + std::to_string(o.max_steps));
  s.max_steps = o.max_steps;
  s.precisions = runs::parse_precisions(o.precision);
  return s;
}

int run(const AdviceSettings& s, StudyRun& study) {
  const AdviceResult r = run_advice(study.problems(), study.integrators(), s, study.control());
  const Table advice = r.table(), points = r.points_table();
  study.manifest["advice_target"] = s.target.text();
  study.manifest["precisions"] = runs::precisions_json(s.precisions);
  study.publish({&advice, &points}, advice, r.references);
  return r.complete() ? 0 : kExitIncomplete;
}

}  // namespace

void add_advise(CLI::App& app, Invocation& inv) {
  add_study_command(
      app, inv,
      StudyCommand<Options, AdviceSettings>{
          .about = {.name = "advise",
                    .description =
                        "The largest dt each integrator can take for an error target, verified at that dt, and its "
                        "cost in force evaluations (default problems: spring, kepler-eccentric, cloth). `odeval report "
                        "DIR` plots it.",
                    .default_problems = {"spring", "kepler-eccentric", "cloth"}},
          .add_options = add_options,
          .settings = settings,
          .run = run});
}

}  // namespace odeval::cli

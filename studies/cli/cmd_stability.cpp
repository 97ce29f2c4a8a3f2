// odeval stability: the largest dt below which every dt is stable, its
// islands, beside the theoretical and linear limits.
#include "common.hpp"

#include <odeval/runs/manifest.hpp>
#include <odeval/runs/stability.hpp>

namespace odeval::cli {

using execution::RunControl;
using output::prepare_output_dir;
using output::Table;
using runs::make_manifest;
using runs::run_stability;
using runs::stability_memory;
using runs::StabilityResult;
using runs::StabilitySettings;

namespace {

struct Args {
  Selection selection;
  Control control;
  double periods = 0;
  bool implicit_frame_time_only = false;
};

int run(const Args& a, const std::string& command_line) {
  StabilitySettings s;
  if (a.periods != 0) {
    require_positive("--periods", a.periods);
    s.periods = a.periods;
  }
  s.bisect_implicit_on_stiff = !a.implicit_frame_time_only;
  const StudyInputs in =
      load_study_inputs(a.selection, a.control, {"spring", "kepler-circular", "kepler-eccentric", "cloth"});
  const auto& problems = in.problems;
  const auto& integrators = in.integrators;
  const RunControl& rc = in.control;
  refuse_if_too_large("stability", stability_memory(problems, integrators, rc.jobs),
                      size_inputs(a.selection, problems));
  prepare_output_dir(a.control.out);
  const StabilityResult r = run_stability(problems, integrators, s, rc);
  const Table t = r.table();
  publish(a.control, {&t}, t, make_manifest(problems, integrators, command_line));
  return 0;
}

}  // namespace

void add_stability(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "stability",
      "Largest dt below which every dt is stable (bisection, then a 1% grid below), islands of stability above it, "
      "beside the theoretical and linear limits");
  args->selection.add_options(*cmd);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  cmd->add_option("--periods", args->periods, "Span in periods (default: the problem's drift span)");
  cmd->add_flag("--implicit-frame-time-only", args->implicit_frame_time_only,
                "On stiff problems, run implicit methods at the frame time 1/60 s only (no bisection)");
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

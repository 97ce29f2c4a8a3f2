// odeval crosscheck: every reference against the most accurate solution of
// each problem (the closed form, else rkf78-long-double), with the accuracy
// bars they must meet.
#include "common.hpp"

#include <odeval/runs/crosscheck.hpp>
#include <odeval/runs/manifest.hpp>

namespace odeval::cli {

using output::prepare_output_dir;
using output::Table;
using runs::CrosscheckResult;
using runs::CrosscheckSettings;
using runs::describe_references;
using runs::make_manifest;
using runs::run_crosscheck;

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  std::vector<std::string> references;
  std::optional<double> periods;
  bool all_pairings = false;
};

int run(const Args& a, const std::string& command_line) {
  if (a.periods) require_positive("--periods", *a.periods);
  StudyInputs in = load_study_inputs(a.selection, a.control);
  in.control.references = a.cache.open();
  prepare_output_dir(a.control.out);
  CrosscheckSettings settings{a.references, a.all_pairings, a.periods};
  CrosscheckResult result;
  try {
    result = run_crosscheck(in.problems, settings, in.control);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const Table t = result.table();
  nlohmann::json manifest = make_manifest(in.problems, {}, command_line);
  manifest["references_used"] = describe_references(result.truths);
  report_reference_work("crosscheck", *in.control.references, &manifest);
  publish(a.control, {&t}, t, manifest);
  return result.all_pass() ? 0 : kExitFailure;
}

}  // namespace

void add_crosscheck(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "crosscheck", "Check every reference against the closed forms, or against rkf78-long-double where there is none");
  args->selection.add_options(*cmd, false);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_option("-r,--reference", args->references,
                  "Reference to check (repeatable; default: every one that makes sense on the problem)");
  cmd->add_flag("--all-pairings", args->all_pairings,
                "Also check the pairings skipped as senseless (CVODE Adams on a stiff problem, ...)");
  cmd->add_option("--periods", args->periods, "Span in time scales (default: 10; a stiff problem's convergence span)");
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

// odeval crosscheck: every reference against the most accurate solution of
// each problem (the closed form, else rkf78-long-double), with the accuracy
// bars they must meet.
#include "study_command.hpp"

#include <odeval/runs/crosscheck.hpp>

namespace odeval::cli {

using runs::CrosscheckResult;
using runs::CrosscheckSettings;
using runs::run_crosscheck;

namespace {

void add_options(CLI::App& cmd, CrosscheckSettings& s) {
  cmd.add_option("-r,--reference", s.references,
                 "Reference to check (repeatable; default: every one that makes sense on the problem)");
  cmd.add_flag("--all-pairings", s.all_pairings,
               "Also check the pairings skipped as senseless (CVODE Adams on a stiff problem, ...)");
  cmd.add_option("--periods", s.periods, "Span in time scales (default: 10; a stiff problem's convergence span)");
}

CrosscheckSettings settings(const CrosscheckSettings& s) {
  if (s.periods) require_positive("--periods", *s.periods);
  return s;
}

// An unknown reference name is bad usage: std::invalid_argument, exit status 2.
int run(const CrosscheckSettings& s, StudyRun& study) {
  const CrosscheckResult result = run_crosscheck(study.problems(), s, study.control());
  const Table t = result.table();
  study.publish({&t}, t, result.truths);
  return result.all_pass() ? 0 : kExitFailure;
}

}  // namespace

void add_crosscheck(CLI::App& app, Invocation& inv) {
  add_study_command(app, inv,
                    StudyCommand<CrosscheckSettings>{
                        .about = {.name = "crosscheck",
                                  .description = "Check every reference against the closed forms, or against "
                                                 "rkf78-long-double where there is none",
                                  .integrators = false},
                        .add_options = add_options,
                        .settings = settings,
                        .run = run});
}

}  // namespace odeval::cli

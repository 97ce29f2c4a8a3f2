// odeval crosscheck: the references against the closed forms, or against
// each other, with the bars they must meet.
#include "common.hpp"

#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/studies/manifest.hpp>
#include <odeval/studies/metrics.hpp>
#include <odeval/studies/problem_reference.hpp>
#include <odeval/studies/reference_source.hpp>

#include <cmath>

namespace odeval::cli {

namespace {

struct Args {
  Selection selection;
  Control control;
  CacheOptions cache;
  double periods = 10;
};

template <class F>
bool has_force(const Problem& p) {
  for (const auto& f : p.system.forces()) {
    if (dynamic_cast<const F*>(f.get())) return true;
  }
  return false;
}

// The bars of the reference issue, at the references' default tolerances:
// orbits are harder for BDF (a stiff method) than oscillations.
Real bound(const Problem& p, const std::string& reference, bool against_closed_form) {
  if (!against_closed_form) return 1e-6;
  if (has_force<Gravitation>(p)) return reference == "cvode-adams" ? 2e-8 : reference == "cvode-bdf" ? 3e-7 : 1e-10;
  if (has_force<SpringNetwork>(p) || has_force<GridSprings>(p)) return reference == "gsl-rk8pd" ? 1e-11 : 1e-9;
  return 1e-10;
}

int run(const Args& a, const std::string& command_line) {
  require_positive("--periods", a.periods);
  const auto problems = a.selection.load_problems();
  const std::shared_ptr<ReferenceSource> references = a.cache.open();
  prepare_output_dir(a.control.out);
  Table t;
  t.name = "crosscheck";
  t.title = "Reference cross-check";
  t.columns = {"problem", "reference", "against",         "error_position", "error_velocity",
               "bound",   "steps",     "rhs_evaluations", "verdict"};
  bool all_pass = true;
  for (const Problem& p : problems) {
    const Real span = a.periods * p.scales.time;
    // 197 outputs over the span: not commensurate with the period.
    const std::vector<Real> times = output_times(p.t0, p.t0 + span, span / 197);
    const bool exact = static_cast<bool>(p.exact);
    const std::string truth_name = exact ? "closed-form" : "gsl-rk8pd";
    const ProblemReference truth = references->get(p, times, ReferenceRequest{truth_name}, a.control.stop);
    std::vector<std::string> candidates = {"cvode-adams", "cvode-bdf"};
    if (exact) candidates.push_back("gsl-rk8pd");
    for (const auto& name : candidates) {
      const ProblemReference r = references->get(p, times, ReferenceRequest{name}, a.control.stop);
      const Real b = bound(p, name, exact);
      if (!truth.ok() || !r.ok()) {
        all_pass = false;
        t.rows.push_back(
            {p.name, name, truth_name, {}, {}, b, {}, {}, "FAILED: " + (r.ok() ? truth.failure : r.failure)});
        continue;
      }
      const auto [ep, ev] = reference_difference(r, truth, p.scales);
      const bool pass = ep <= b && ev <= b;
      all_pass = all_pass && pass;
      t.rows.push_back({p.name, name, truth_name, ep, ev, b, static_cast<std::int64_t>(r.statistics.steps),
                        static_cast<std::int64_t>(r.statistics.rhs_evaluations), pass ? "PASS" : "FAIL"});
    }
  }
  t.notes.push_back("Errors: max over the output times of the scaled position (velocity) error, DESIGN.md section 5.");
  t.notes.push_back("Problems without a closed form are checked against GSL rk8pd (bound 1e-6).");
  nlohmann::json manifest = make_manifest(problems, {}, command_line);
  report_reference_work("crosscheck", *references, &manifest);
  publish(a.control, {&t}, t, manifest);
  return all_pass ? 0 : kExitFailure;
}

}  // namespace

void add_crosscheck(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("crosscheck", "Check CVODE and GSL against the closed forms (or each other)");
  args->selection.add_options(*cmd, false);
  args->control.add_options(*cmd);
  args->control.stop = inv.stop;
  args->control.run = &inv.run;
  args->cache.add_options(*cmd);
  cmd->add_option("--periods", args->periods, "Span in periods (time scales)")->capture_default_str();
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

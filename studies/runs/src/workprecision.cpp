#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/cost.hpp>
#include <odeval/runs/workprecision.hpp>

#include <algorithm>
#include <cmath>

namespace odeval::runs {

using execution::in_shard;
using execution::parallel_for;
using execution::Progress;
using execution::RunControl;
using output::add_row;
using output::Cell;
using output::Table;
using references::position_error;
using references::ProblemReference;
using references::ReferenceError;
using references::ReferenceRequest;
using references::solve_reference;

WorkPrecisionResult run_workprecision(const std::vector<Problem>& problems, const ConvergenceResult& convergence,
                                      const WorkPrecisionSettings& settings, const RunControl& control) {
  WorkPrecisionResult result;
  Table& t = result.table;
  t.name = "workprecision";
  t.title = "Work-precision: error against cost";
  // precision beside method: a float case's points are rows of their own.
  t.columns = {"problem", "method", "precision", "kind", "dt", "tolerance"};
  for (auto& c : cost_columns()) t.columns.push_back(c);
  for (const char* c : {"error_position", "wall_seconds", "status", "reference_error"}) t.columns.push_back(c);
  const std::size_t blank_cost = cost_columns().size();
  // The error of the reference every row is judged against (measured).
  const auto judged_by = [](const ReferenceError& e) { return e.measured() ? Cell{e.position} : Cell{}; };
  // An integrator's rows: its convergence points.
  const auto add_integrator_rows = [&](Precision precision, std::int64_t offset) {
    for (const auto& c : convergence.cases) {
      if (c.precision != precision) continue;
      for (const auto& pt : c.points) {
        std::vector<Cell> row = {c.problem, c.integrator, precision_name(c.precision), "integrator", pt.dt, {}};
        const std::vector<Cell> cost = cost_cells(integrator_cost(pt.force_evaluations, pt.linear_algebra));
        row.insert(row.end(), cost.begin(), cost.end());
        row.insert(row.end(), {pt.diverged ? Cell{} : Cell{pt.error_position}, pt.wall_seconds,
                               pt.diverged ? "diverged" : "ok", judged_by(c.reference->error)});
        add_row(t, c.case_index + offset, std::move(row));
      }
    }
  };
  struct Job {
    std::size_t problem;
    std::string reference;
    Real tolerance;
    std::int64_t index;
  };
  std::vector<Job> jobs;
  std::size_t index = 0;
  auto swept = [&](const std::string& name) {
    if (settings.reference_problems.empty()) return true;
    for (const auto& n : settings.reference_problems) {
      if (n == name) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (!swept(problems[i].name)) continue;
    const bool stiff = problems[i].stiffness == Stiffness::stiff;
    for (const auto& r : stiff ? settings.stiff_references : settings.references) {
      for (Real tol : settings.tolerances) {
        // Numbered after the double convergence cases, whose rows come
        // first; the float cases' rows follow them.
        if (in_shard(control, index))
          jobs.push_back({i, r, tol, convergence.cases_per_precision + static_cast<std::int64_t>(index)});
        ++index;
      }
    }
  }
  add_integrator_rows(Precision::double_precision, 0);
  std::vector<std::vector<Cell>> rows(jobs.size());
  std::vector<bool> failed(jobs.size(), false);
  Progress progress("workprecision", jobs.size(), control.progress);
  parallel_for(jobs.size(), control.jobs, control.stop, [&](std::size_t n) {
    const Job& job = jobs[n];
    const Problem& p = problems[job.problem];
    const ProblemReference& truth = *convergence.references[job.problem];
    // The references are solved in double.
    std::vector<Cell> row = {p.name, job.reference, precision_name(Precision::double_precision), "reference",
                             {},     job.tolerance};
    if (!truth.ok()) {
      failed[n] = true;
      const ReferenceFailure why(truth.name, "reference-failed", 0, truth.failure);
      row.insert(row.end(), blank_cost, Cell{});
      row.insert(row.end(), {Cell{}, Cell{}, std::string("failed: ") + why.what()});
    } else {
      // Solved once per problem, solver and tolerance, like every reference
      // (and served from the cache with the wall time it took when solved).
      const ProblemReference sol =
          solve_reference(control, p, truth.times, ReferenceRequest{.name = job.reference, .tolerance = job.tolerance});
      if (sol.ok()) {
        Real worst = 0;
        for (std::size_t k = 0; k < truth.times.size(); ++k) {
          worst = std::max(worst, position_error(sol.states[k], truth.states[k], p.scales));
        }
        const std::vector<Cell> cost = cost_cells(reference_cost(sol.statistics));
        row.insert(row.end(), cost.begin(), cost.end());
        row.insert(row.end(), {worst, sol.solve_seconds, "ok"});
      } else {
        failed[n] = true;
        row.insert(row.end(), blank_cost, Cell{});
        row.insert(row.end(), {Cell{}, Cell{}, "failed: " + sol.failure});
      }
    }
    row.push_back(judged_by(truth.error));
    rows[n] = std::move(row);
    progress.advance();
  });
  for (std::size_t n = 0; n < rows.size(); ++n) {
    add_row(t, jobs[n].index, std::move(rows[n]));
    if (failed[n]) result.complete = false;
  }
  add_integrator_rows(Precision::float_precision, static_cast<std::int64_t>(index));
  t.notes.push_back(
      "Integrators: the convergence ladder. References: rtol = atol (scaled by L and V) = tolerance; "
      "errors against the problem's convergence reference, whose own measured error is reference_error; "
      "force_evaluations = RHS evaluations "
      "(difference-quotient Jacobian evaluations, if any, excluded); a reference's wall_seconds is its solve's, as "
      "measured when it was solved (a cached reference keeps it). On stiff problems only CVODE BDF is "
      "swept: the explicit references would take steps below the explicit integrators' stability limit.");
  if (std::any_of(convergence.cases.begin(), convergence.cases.end(),
                  [](const ConvergenceCase& c) { return c.precision == Precision::float_precision; })) {
    t.notes.push_back(
        "precision: the scalar a row's runs stepped in. An integrator's float rows are its float convergence points "
        "(the same dt, so the same work; the error is the float run's against the same double reference, "
        "docs/precision.md). The references are solved in double: their rows say double.");
  }
  t.notes.push_back(
      "Cost (docs/metrics.md): jacobian_evaluations, factorisations and linear_solves are the implicit methods' "
      "(odeval's implicit integrators, CVODE BDF, GSL msbdf); jacobian_cost, factorisation_cost and solve_cost what "
      "one of each took in force evaluations, measured in that run against its own force evaluations; work = "
      "force_evaluations + the linear algebra so weighted, the figure's work axis. GSL msbdf reports no "
      "factorisations or solves: its linear algebra is the rest of its solve beyond the force and Jacobian "
      "evaluations. Explicit methods: work = force_evaluations. xpbd: force_evaluations counts one per substep "
      "(its prediction) and one per constraint sweep, a sweep weighted as one force evaluation, not measured: a "
      "sweep takes longer (docs/performance.md#xpbd), so its work is a lower bound.");
  return result;
}

}  // namespace odeval::runs

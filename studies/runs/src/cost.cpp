#include <odeval/runs/cost.hpp>

#include <cmath>

namespace odeval::runs {

using output::Cell;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// One operation of `seconds` against `unit` seconds a force evaluation: its
// cost in force evaluations (NaN where none was made or nothing was timed).
Real each(double seconds, std::int64_t count, double unit) { return count > 0 && unit > 0 ? seconds / unit : kNaN; }

// count x cost, 0 where there are none.
Real times(std::int64_t count, Real cost) {
  return count > 0 && std::isfinite(cost) ? static_cast<Real>(count) * cost : 0;
}

}  // namespace

RunCost integrator_cost(std::uint64_t force_evaluations, const LinearAlgebraWork& w) {
  RunCost c;
  c.force_evaluations = static_cast<std::int64_t>(force_evaluations);
  c.work = static_cast<Real>(force_evaluations);
  if (w.jacobian_evaluations == 0 && w.factorisations == 0 && w.solves == 0) return c;  // explicit
  c.jacobian_evaluations = static_cast<std::int64_t>(w.jacobian_evaluations);
  c.factorisations = static_cast<std::int64_t>(w.factorisations);
  c.linear_solves = static_cast<std::int64_t>(w.solves);
  // The unit: this run's own force evaluations (timed by the method).
  const double unit = w.force_evaluation_seconds;
  c.jacobian_cost = each(w.jacobian_seconds, *c.jacobian_evaluations, unit);
  c.factorisation_cost = each(w.factorisation_seconds, *c.factorisations, unit);
  c.solve_cost = each(w.solve_seconds, *c.linear_solves, unit);
  c.linear_algebra = times(*c.jacobian_evaluations, c.jacobian_cost) + times(*c.factorisations, c.factorisation_cost) +
                     times(*c.linear_solves, c.solve_cost);
  c.work += c.linear_algebra;
  return c;
}

RunCost reference_cost(const SolverStatistics& s) {
  RunCost c;
  c.force_evaluations = s.rhs_evaluations;
  c.work = static_cast<Real>(s.rhs_evaluations);
  const bool linear_algebra = s.jacobian_evaluations > 0 || s.linear_setups != 0 || s.linear_solves != 0;
  if (!linear_algebra) return c;  // explicit, Adams with fixed-point iteration, or a closed form
  c.jacobian_evaluations = s.jacobian_evaluations;
  if (s.linear_setups >= 0) c.factorisations = s.linear_setups;
  if (s.linear_solves >= 0) c.linear_solves = s.linear_solves;
  const double unit = s.rhs_evaluation_seconds;
  if (!(unit > 0)) return c;  // nothing timed
  c.jacobian_cost = each(s.jacobian_evaluation_seconds, s.jacobian_evaluations, unit);
  c.linear_algebra = times(s.jacobian_evaluations, c.jacobian_cost);
  if (c.factorisations) {
    c.factorisation_cost = each(s.linear_setup_seconds, *c.factorisations, unit);
    c.linear_algebra += times(*c.factorisations, c.factorisation_cost);
  }
  if (c.linear_solves) {
    c.solve_cost = each(s.linear_solve_seconds, *c.linear_solves, unit);
    c.linear_algebra += times(*c.linear_solves, c.solve_cost);
  }
  c.linear_algebra += s.linear_algebra_seconds / unit;  // GSL msbdf's unseparated rest
  c.work += c.linear_algebra;
  return c;
}

std::vector<std::string> cost_columns() {
  return {"force_evaluations", "jacobian_evaluations", "factorisations", "linear_solves",
          "jacobian_cost",     "factorisation_cost",   "solve_cost",     "work"};
}

std::vector<Cell> cost_cells(const RunCost& c) {
  const auto count = [](const std::optional<std::int64_t>& n) { return n ? Cell{*n} : Cell{}; };
  const auto real = [](Real x) { return std::isfinite(x) ? Cell{x} : Cell{}; };
  return {c.force_evaluations,   count(c.jacobian_evaluations), count(c.factorisations), count(c.linear_solves),
          real(c.jacobian_cost), real(c.factorisation_cost),    real(c.solve_cost),      c.work};
}

}  // namespace odeval::runs

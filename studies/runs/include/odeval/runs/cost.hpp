#pragma once
// The cost of a run in force-evaluation equivalents (docs/metrics.md,
// "Cost"): its force evaluations plus what its linear algebra took, each
// Jacobian evaluation, factorisation and linear solve weighted by its
// measured time against the same run's force evaluations. Explicit methods
// cost their force evaluations.

#include <odeval/core/integrator.hpp>
#include <odeval/output/table.hpp>
#include <odeval/reference/reference.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace odeval::runs {

struct RunCost {
  std::int64_t force_evaluations = 0;
  // Counts; empty where the method has none (explicit) or does not report
  // them (GSL msbdf's factorisations and solves).
  std::optional<std::int64_t> jacobian_evaluations;
  std::optional<std::int64_t> factorisations;
  std::optional<std::int64_t> linear_solves;
  // The measured cost of one of each, in force evaluations (NaN where there
  // are none, or where the time is not separable: GSL msbdf's factorisations
  // and solves together are in linear_algebra_cost).
  Real jacobian_cost = std::numeric_limits<Real>::quiet_NaN();
  Real factorisation_cost = std::numeric_limits<Real>::quiet_NaN();
  Real solve_cost = std::numeric_limits<Real>::quiet_NaN();
  // The whole run's linear algebra (Jacobians, factorisations, solves), in
  // force evaluations; 0 for the explicit methods.
  Real linear_algebra = 0;
  // force_evaluations + linear_algebra.
  Real work = 0;
};

// A fixed-step integrator's run: its force evaluations and linear algebra.
[[nodiscard]] RunCost integrator_cost(std::uint64_t force_evaluations, const LinearAlgebraWork& work);

// A reference's solve, from its statistics.
[[nodiscard]] RunCost reference_cost(const SolverStatistics& statistics);

// The cost columns, in the order of cost_cells.
[[nodiscard]] std::vector<std::string> cost_columns();
[[nodiscard]] std::vector<output::Cell> cost_cells(const RunCost& cost);

}  // namespace odeval::runs

#pragma once
// The work-precision study: error against force (right-hand side)
// evaluations and against wall time, for the integrators over their dt ladder
// and for the numerical references over a range of tolerances.

#include <odeval/runs/convergence.hpp>

namespace odeval::runs {

struct WorkPrecisionSettings {
  std::vector<std::string> references = {"cvode-adams", "cvode-bdf", "gsl-rk8pd"};
  // On stiff problems (Stiffness::stiff) the references swept instead: the
  // explicit and Adams methods would be held to steps of order 1 / w_max,
  // the explicit integrators' own limit, and the comparison that matters is
  // the implicit integrators at large dt against BDF.
  std::vector<std::string> stiff_references = {"cvode-bdf"};
  std::vector<Real> tolerances = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  // Problems whose references are swept over the tolerances (empty: all);
  // the integrators' points come from the convergence result for every problem.
  std::vector<std::string> reference_problems;
};

struct WorkPrecisionResult {
  output::Table table;
  bool complete = true;
};

// `convergence` supplies the integrators' points (a study computes it once);
// the references are measured against each problem's convergence reference.
[[nodiscard]] WorkPrecisionResult run_workprecision(const std::vector<Problem>& problems,
                                                    const ConvergenceResult& convergence,
                                                    const WorkPrecisionSettings& settings,
                                                    const execution::RunControl& control);

}  // namespace odeval::runs

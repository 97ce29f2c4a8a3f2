#pragma once
// A SUNLinearSolver that forwards every operation to another one and times
// its setups (a direct solver's factorisations) and its solves: what a
// CVODE BDF step costs beside its force and Jacobian evaluations, measured
// in the solve itself. Internal to the reference library.

#include <sundials/sundials_linearsolver.h>

namespace odeval::detail {

struct LinearSolverTimes {
  double setup_seconds = 0;
  double solve_seconds = 0;
  long solves = 0;
};

// A new solver over `inner` (which stays the caller's, and must outlive
// it), adding to `times`. SUNLinSolFree frees the wrapper only. Returns
// NULL when out of memory.
[[nodiscard]] SUNLinearSolver make_timed_linear_solver(SUNLinearSolver inner, LinearSolverTimes* times,
                                                       SUNContext context);

}  // namespace odeval::detail

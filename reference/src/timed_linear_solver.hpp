#pragma once
// A SUNLinearSolver that forwards every operation to another one and times
// its setups (a direct solver's factorisations) and its solves: what a
// CVODE BDF step costs beside its force and Jacobian evaluations, measured
// in the solve itself. Internal to the reference library.

#include <odeval/core/sampled_timer.hpp>

#include <sundials/sundials_linearsolver.h>

namespace odeval::detail {

struct LinearSolverTimes {
  SampledTimer setups;
  SampledTimer solves;  // solves.calls(): the solves made
};

// A new solver over `inner` (which stays the caller's, and must outlive
// it), adding to `times`. SUNLinSolFree frees the wrapper only. Returns
// NULL when out of memory.
[[nodiscard]] SUNLinearSolver make_timed_linear_solver(SUNLinearSolver inner, LinearSolverTimes* times,
                                                       SUNContext context);

}  // namespace odeval::detail

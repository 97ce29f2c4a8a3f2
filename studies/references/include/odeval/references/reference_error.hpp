#pragma once
// How a reference's own global error is measured (docs/references.md), at
// the reference's output times, in the units of every error it judges:
//   closed form        its double evaluation against its long double one;
//   rkf78-long-double  self-convergence: the same solver at tau / 1000
//                      (tau its tolerance; tau / 10 on a stiff problem,
//                      where a thousandth costs minutes), in long double;
//   any other solver   against rkf78-long-double at its default tolerance,
//                      whose own error on the built-in problems is 100 to
//                      10^4 times smaller (the extended reference's tests).
// Where the forces have no long double evaluation, a double solver is
// measured by self-convergence instead, only at tau >= 1e-12: tighter, its
// tau / 1000 solution would be rounding, not a better solution.
// A numerical reference's estimate is never below half an ulp of its
// coordinates (its states are stored in double). Two double solvers that
// agree would bound only the weaker one's error; no estimate here is an
// agreement of that kind.

#include <odeval/problems/problem.hpp>
#include <odeval/references/problem_reference.hpp>

#include <stop_token>
#include <string>

namespace odeval::references {

// The error of `ref` (solved for `request` on `p`). Never throws for a
// failing measurement: the result then says why in `method`. Throws
// Interrupted when `stop` is triggered.
[[nodiscard]] ReferenceError measure_reference_error(const Problem& p, const ProblemReference& ref,
                                                     const ReferenceRequest& request, std::stop_token stop = {});

// What measure_reference_error would do for reference `name` on `p`, as
// text for the cache key (the measurement is part of a cached entry).
[[nodiscard]] std::string reference_error_plan(const Problem& p, const std::string& name,
                                               const ReferenceRequest& request);

// The tightest tolerance at which a double solver's self-convergence is
// trusted (its tau / 1000 run must still be above double's rounding).
inline constexpr Real kDoubleSelfConvergenceTolerance = 1e-12;
// The extended reference's finest self-convergence tolerance: 1e-19, about
// long double's epsilon (tighter, its error estimate itself is rounding and
// the steps multiply without converging).
inline constexpr Real kExtendedFinestTolerance = 1e-19;

}  // namespace odeval::references

#pragma once
// The reference trajectory of a problem at a set of output times, computed
// once and shared by every integrator and dt of a study, with its own error
// measured (reference_error.hpp), never assumed from its tolerance.

#include <odeval/problems/problem.hpp>
#include <odeval/reference/reference.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

namespace odeval::references {

// An estimate of a reference's global error at its output times: the
// maximum over the times of the scaled position and velocity errors
// (docs/metrics.md), and how it was obtained.
struct ReferenceError {
  Real position = std::numeric_limits<Real>::quiet_NaN();
  Real velocity = std::numeric_limits<Real>::quiet_NaN();
  // e.g. "closed form in double against long double"; when not measured,
  // why not ("not measured: ...").
  std::string method;
  Real seconds = 0;  // wall time of the measurement
  [[nodiscard]] bool measured() const { return std::isfinite(position); }
};

// The solution itself (times, states, statistics, tolerances and the
// solver's own description, `settings`) is the reference library's
// ReferenceSolution, held once; a problem's reference adds whose it is,
// which solver, whether it failed and its measured error.
struct ProblemReference : ReferenceSolution {
  std::string problem;   // the problem's name
  std::string name;      // "closed-form", "gsl-rk8pd", ...
  std::string failure;   // non-empty when the reference failed (names the solver's flag)
  ReferenceError error;  // measured when the request asked for it
  // Wall time of the solve (a reference served from the cache keeps the time
  // measured when it was computed).
  Real solve_seconds = 0;
  [[nodiscard]] bool ok() const { return failure.empty(); }
  // "name (settings)", or the name alone where the solver gave no settings.
  [[nodiscard]] std::string label() const { return name + (settings.empty() ? "" : " (" + settings + ")"); }
};

// Everything besides the problem and the output times that decides a
// reference solution: which solver, its settings, and whether its error is
// measured.
struct ReferenceRequest {
  std::string name{};          // "closed-form" or a catalog name; empty: default_reference
  bool measure_error = false;  // also measure the reference's own error (reference_error.hpp)
  long max_steps = 0;          // the solver's steps per output (0: its default)
  Real tolerance = 0;          // the solver's rtol = atol (scaled by L, V); 0: its default
  // CVODE's N_Vector (ReferenceOptions::vector): "odeval", "sundials-serial";
  // empty: the default.
  std::string vector{};
};

// The reference used when none is named (docs/references.md): the closed
// form where there is one; else, on a non-stiff problem, the extended-
// precision rkf78-long-double (a few-body orbit costs it hundredths of a
// second, and it leaves the studies no floor of its own: rk8pd's error on
// the figure-eight is 1e-12); on a stiff one GSL rk8pd, whose error there is
// 1e-15 to 1e-13, measured, while rkf78-long-double would cost 10 to 40 times
// as much.
[[nodiscard]] std::string default_reference(const Problem& p);

// Options for a numerical reference on this problem (tolerances scaled by the
// problem's length and velocity scales).
[[nodiscard]] ReferenceOptions reference_options(const Problem& p);

// The options the first solver of `request` gets on `p`.
[[nodiscard]] ReferenceOptions reference_options(const Problem& p, const ReferenceRequest& request);

// Solves the request's reference on `p` at `times` and, when asked, measures
// its error. A failing solver is recorded in `failure`, never thrown (a
// failing measurement in error.method). A triggered `stop` ends the solves
// with Interrupted (thrown, never recorded). Unknown names throw
// std::invalid_argument.
[[nodiscard]] ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times,
                                                       const ReferenceRequest& request, std::stop_token stop = {});

// The reference `name` ("closed-form" or a catalog name) for `p`; throws
// std::invalid_argument on an unknown name or a closed form `p` lacks.
[[nodiscard]] std::unique_ptr<Reference> make_problem_reference(const Problem& p, const std::string& name,
                                                                const ReferenceOptions& options);

// How far apart two solutions of one problem at the same times are: the
// maximum over the times of the scaled position and velocity errors of `a`
// against `b` (docs/metrics.md).
struct ReferenceDifference {
  Real position = 0;
  Real velocity = 0;
};
[[nodiscard]] ReferenceDifference reference_difference(const ProblemReference& a, const ProblemReference& b,
                                                       const Scales& scales);

// Output times t0 + k * interval for k = 1 .. whole_steps(t0, t_end, interval)
// (odeval/core/integrate.hpp): where the interval divides the span by the
// driver's rule, the last of them is the span's end.
[[nodiscard]] std::vector<Real> output_times(Real t0, Real t_end, Real interval);

}  // namespace odeval::references

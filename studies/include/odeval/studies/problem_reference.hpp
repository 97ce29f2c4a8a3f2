#pragma once
// The reference trajectory of a problem at a set of output times, computed
// once and shared by every integrator and dt of a study, with its adequacy
// margin: its agreement with a second, independent reference.

#include <odeval/problems/problem.hpp>
#include <odeval/reference/reference.hpp>

#include <stop_token>
#include <string>
#include <vector>

namespace odeval {

struct ProblemReference {
  std::string name;      // "closed-form", "gsl-rk8pd", ...
  std::string settings;  // the solver's own description
  std::vector<Real> times;
  std::vector<State> states;
  SolverStatistics statistics;
  std::string failure;  // non-empty when the reference failed (names the solver's flag)
  // Agreement with the second reference: max over times of the scaled
  // position error (DESIGN.md section 5). NaN when not computed.
  std::string second_name;
  Real agreement = 0;
  // The error level below which this reference cannot resolve an
  // integrator's error: roundoff for a closed form, else `agreement`.
  Real resolution = 0;
  // Wall time of the first solver's solve (a reference served from the cache
  // keeps the time measured when it was computed).
  Real solve_seconds = 0;
  [[nodiscard]] bool ok() const { return failure.empty(); }
};

// Everything besides the problem and the output times that decides a
// reference solution: which solver, its settings, and the cross-check.
struct ReferenceRequest {
  std::string name;          // "closed-form" or a catalog name; empty: default_reference
  bool cross_check = false;  // also solve the second reference and measure the agreement
  long max_steps = 0;        // the first solver's steps per output (0: its default)
  Real tolerance = 0;        // the first solver's rtol = atol (scaled by L, V); 0: its default
  // CVODE's N_Vector, for the first solver and the cross-check's alike:
  // "odeval", "sundials-serial" (ReferenceOptions::vector); empty: the default.
  std::string vector{};
};

// The reference used when none is named: the closed form where there is one,
// else GSL rk8pd, stiff problems included. At the studies' tolerances
// (1e-10 to 1e-14) accuracy, not stability, bounds the steps on every
// built-in problem, and there rk8pd is both the more accurate (DESIGN.md
// section 4: 6e-12 on orbits against BDF's 6e-8) and the cheaper: over the
// drift spans, 0.04 s against CVODE BDF's 4.4 s on the rope, 0.7 against 26
// on the cloth, 0.8 against 19 on the stiff chain (README, References).
[[nodiscard]] std::string default_reference(const Problem& p);

// Options for a numerical reference on this problem (tolerances scaled by the
// problem's length and velocity scales).
[[nodiscard]] ReferenceOptions reference_options(const Problem& p);

// The options the first solver of `request` gets on `p`.
[[nodiscard]] ReferenceOptions reference_options(const Problem& p, const ReferenceRequest& request);

// The options the cross-check's solver of `request` gets on `p`: the
// defaults of reference_options(p), with the request's vector.
[[nodiscard]] ReferenceOptions cross_check_options(const Problem& p, const ReferenceRequest& request);

// The cross-check's solver for a first reference `first` on `p`: one of
// another family. After rk8pd, CVODE BDF on a stiff problem (Adams'
// fixed-point iteration would crawl along its fastest modes), else Adams.
[[nodiscard]] std::string second_reference(const Problem& p, const std::string& first);

// Solves `name` ("closed-form" or a catalog name; empty: default_reference)
// at `times`; with `cross_check`, also the second reference and the agreement.
// A failing solver is recorded in `failure`, never thrown.
// `max_steps` (0: the solver's default) caps the numerical solvers' steps per output.
// A triggered `stop` ends the solves with Interrupted (thrown, never recorded).
[[nodiscard]] ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times,
                                                       const std::string& name, bool cross_check, long max_steps = 0);
[[nodiscard]] ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times,
                                                       const ReferenceRequest& request, std::stop_token stop = {});

// How far apart two solutions of one problem at the same times are: the
// maximum over the times of the scaled position and velocity errors of `a`
// against `b` (DESIGN.md section 5).
struct ReferenceDifference {
  Real position = 0;
  Real velocity = 0;
};
[[nodiscard]] ReferenceDifference reference_difference(const ProblemReference& a, const ProblemReference& b,
                                                       const Scales& scales);

// Output times t0 + k * interval for k = 1 .. floor((t_end - t0) / interval).
[[nodiscard]] std::vector<Real> output_times(Real t0, Real t_end, Real interval);

}  // namespace odeval

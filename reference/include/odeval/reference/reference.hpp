#pragma once
// One interface for every reference solution: CVODE, GSL odeiv2 and the
// closed forms. Given a system, its initial state at t0 and increasing output
// times, a reference returns the state at each time, its statistics and the
// tolerances it was asked for. Its true accuracy is what the cross-check
// measures, not what it claims.
//
// This header speaks core types only: SUNDIALS and GSL stay inside the
// reference library's .cpp files.

#include <odeval/core/particle_system.hpp>
#include <odeval/reference/interrupted.hpp>

#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace odeval {

struct SolverStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long linear_setups = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long linear_iterations = 0;         // Krylov iterations (CVODE SPGMR)
  long jacobian_vector_products = 0;  // matrix-free products J v (CVODE SPGMR)
  // Reals allocated for the Jacobian / Newton matrix: (6N)^2 for a dense one,
  // the number of stored nonzeros for a sparse one, 0 when none is formed
  // (explicit and fixed-point methods, matrix-free Krylov).
  long jacobian_storage = 0;
  // The Newton iterations' linear algebra, where the method has one (CVODE
  // BDF, GSL msbdf): factorisations are linear_setups (CVODE's direct
  // solvers factor at every setup; with matrix-free SPGMR there are none),
  // and linear_solves the solves with the Newton matrix (one per Newton
  // iteration with a direct solver; with SPGMR CVODE skips an iteration's
  // solve when its residual is already within the Krylov tolerance); -1
  // where the solver does not report the count (GSL msbdf reports neither).
  long linear_solves = 0;
  // Measured in the solve, where the method has linear algebra (0
  // otherwise): the typical seconds of one right-hand side evaluation, one
  // Jacobian evaluation, one linear-solver setup and one linear solve
  // (medians over a sample of the calls, odeval/core/sampled_timer.hpp).
  // GSL msbdf factors and solves inside its stepper, unseen: for it
  // linear_algebra_seconds is the rest of the solve beyond its force and
  // Jacobian evaluations (its LU factorisations and solves and its own step
  // bookkeeping), a total; 0 for the others.
  double rhs_evaluation_seconds = 0;
  double jacobian_evaluation_seconds = 0;
  double linear_setup_seconds = 0;
  double linear_solve_seconds = 0;
  double linear_algebra_seconds = 0;
};

struct ReferenceSolution {
  std::vector<Real> times;
  std::vector<State> states;  // states[k] at times[k]
  SolverStatistics statistics;
  Real relative_tolerance = 0;  // 0 for a closed form
  Real absolute_tolerance = 0;  // in units of the scales (see ReferenceOptions)
  std::string settings;         // e.g. "CVODE BDF, dense, rtol 1e-12, atol 1e-12 x (L, V)"
};

// Options common to the numerical references. Zero means "the reference's
// default" (reference/src/defaults.hpp: CVODE rtol = atol = 1e-14, GSL rk8pd
// 1e-13, rkf45 and msbdf 1e-12, 1e6 steps per output interval). An option a
// reference does not have (linear_solver, max_order for GSL; linear_solver for
// Adams) is ignored, so one options struct can serve a whole cross-check.
// Invalid values (negative, non-finite, unknown solver, order out of range)
// make the factory throw std::invalid_argument.
struct ReferenceOptions {
  Real relative_tolerance = 0;
  // Absolute tolerance per component, as a fraction of the problem's scales:
  // atol = absolute_tolerance * length_scale for positions, * velocity_scale
  // for velocities.
  Real absolute_tolerance = 0;
  Real length_scale = 1;
  Real velocity_scale = 1;
  long max_steps = 0;         // per output interval
  std::string linear_solver;  // CVODE BDF: "dense", "klu", "spgmr"; empty: by size
  int max_order = 0;          // CVODE: cap on the method order
  // CVODE's N_Vector: "odeval" (odeval's own, compiled with the project's
  // flags) or "sundials-serial" (SUNDIALS' serial vector); empty: "odeval".
  // Both give the same solution bit for bit (tests/reference).
  std::string vector;
  static constexpr const char* kDefaultVector = "odeval";  // what "" means
  // Asks a solve in progress to stop: the numerical references check it at
  // every right-hand-side evaluation (CVODE can spend seconds between two
  // output times) and throw Interrupted. How to run, not what is solved: no
  // part of a cache key.
  std::stop_token stop;
};

// A reference that did not reach the requested time. `flag` is the solver's
// own name for the failure (e.g. "CV_TOO_MUCH_WORK", "GSL_EMAXITER").
class ReferenceFailure : public std::runtime_error {
 public:
  ReferenceFailure(std::string solver, std::string flag, Real time_reached, const std::string& detail);
  [[nodiscard]] const std::string& solver() const { return solver_; }
  [[nodiscard]] const std::string& flag() const { return flag_; }
  [[nodiscard]] Real time_reached() const { return time_; }

 private:
  std::string solver_;
  std::string flag_;
  Real time_;
};

class Reference {
 public:
  virtual ~Reference() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  // Throws ReferenceFailure when the solver fails, std::invalid_argument on
  // times that are not increasing or start before t0, Interrupted when the
  // options' stop token is triggered.
  [[nodiscard]] virtual ReferenceSolution solve(const ParticleSystem& system, const State& initial, Real t0,
                                                std::span<const Real> times) const = 0;
};

// A closed-form solution: the exact state at time t.
using ExactSolution = std::function<State(Real t)>;

// The reference for problems that have a closed form.
[[nodiscard]] std::unique_ptr<Reference> make_closed_form_reference(ExactSolution exact);

// The numerical references, by name.
struct ReferenceEntry {
  std::string_view name;
  std::string_view summary;
  Real default_tolerance;  // rtol = atol (x the scales) when ReferenceOptions leaves them 0
  std::function<std::unique_ptr<Reference>(const ReferenceOptions&)> make;
};

[[nodiscard]] std::span<const ReferenceEntry> reference_catalog();

// Throws std::invalid_argument listing the valid names when `name` is unknown.
[[nodiscard]] std::unique_ptr<Reference> make_reference(std::string_view name, const ReferenceOptions& options = {});

[[nodiscard]] std::string reference_names(std::string_view separator = ", ");

// The catalog entry `name`; throws std::invalid_argument listing the valid
// names when it is unknown.
[[nodiscard]] const ReferenceEntry& reference_entry(std::string_view name);

// "SUNDIALS 6.4.1, GSL 2.7.1": for manifests.
[[nodiscard]] std::string reference_library_versions();

}  // namespace odeval

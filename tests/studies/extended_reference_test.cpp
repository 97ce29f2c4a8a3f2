// The extended-precision reference, rkf78-long-double, against the closed
// forms evaluated in long double, and the self-convergence estimate of its
// error against its true error.
#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/closed_form.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/references/reference_error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace odeval {

using references::ProblemReference;
using references::ReferenceError;
using references::solve_problem_reference;
namespace {

// 211 output times over 10 time scales (periods): not commensurate with them.
std::vector<Real> ten_periods(const Problem& p) {
  std::vector<Real> times;
  for (int k = 1; k <= 211; ++k) times.push_back(p.t0 + 10 * p.scales.time * k / 211);
  return times;
}

// The scaled position error of `ref` against p's closed form evaluated in
// long double, the difference taken in long double.
Real true_error(const Problem& p, const ProblemReference& ref) {
  const auto exact = make_exact_solution<long double>(*p.closed_form, p.system, p.initial, p.t0);
  long double worst = 0;
  for (std::size_t k = 0; k < ref.times.size(); ++k) {
    const auto truth = exact(ref.times[k]);
    worst = std::max(worst, (scalar_cast<long double>(ref.states[k]).x() - truth.x()).colwise().norm().maxCoeff());
  }
  return static_cast<Real>(worst / p.scales.length);
}

// Half an ulp of the largest coordinate over the outputs, in L: what storing
// the states in double costs any reference.
Real output_rounding(const Problem& p, const ProblemReference& ref) {
  Real largest = 0;
  for (const State& s : ref.states) largest = std::max(largest, s.x().cwiseAbs().maxCoeff());
  return (std::nextafter(largest, 2 * largest) - largest) / 2 / p.scales.length;
}

ProblemReference extended(const Problem& p, Real tolerance = 0, bool measure = false) {
  ProblemReference r = solve_problem_reference(
      p, ten_periods(p), {.name = "rkf78-long-double", .measure_error = measure, .tolerance = tolerance});
  EXPECT_TRUE(r.ok()) << r.failure;
  return r;
}

// At its default tolerance on the oscillators and the falling bodies the
// extended reference is as exact as a solution stored in double can be:
// within 4 half-ulps of the coordinates (the spring's 10.5 at L = 0.5: 7e-15).
TEST(ExtendedReference, OnTheOscillatorsAndFallingBodiesItIsExactToTheRoundingOfItsOutput) {
  for (const char* name : {"spring", "spring-damped-under", "spring-damped-critical", "spring-damped-over", "free-fall",
                           "projectile-drag"}) {
    SCOPED_TRACE(name);
    const Problem p = make_problem(name);
    const ProblemReference r = extended(p);
    EXPECT_LE(true_error(p, r), 4 * output_rounding(p, r));
  }
}

// Kepler, e = 0.6, over 10 periods: 4.5e-14 of L at the default tolerance
// 1e-16 (gsl-rk8pd at 1e-13 reaches 5e-12, CVODE Adams at 1e-14 7e-10), and
// 3e-16 at 1e-18, inside the target of 1e-15. Below that its error stops
// falling: 5e-16 at 1e-19 (the rounding of its thousands of steps, which the
// orbit turns into a phase error).
TEST(ExtendedReference, OnTheEccentricKeplerOrbitItReaches1e15) {
  const Problem p = make_problem("kepler-eccentric");
  EXPECT_LT(true_error(p, extended(p)), 1e-13);
  EXPECT_LT(true_error(p, extended(p, 1e-18)), 1e-15);
  const Problem circle = make_problem("kepler-circular");
  EXPECT_LT(true_error(circle, extended(circle, 1e-18)), 1e-15);
}

// The self-convergence estimate (the same solver at tau / 1000) against
// the true error, from 1e-12 to the default 1e-16: within a factor 10 either
// way (measured: within 25%, the floor of the output rounding aside).
TEST(ExtendedReference, ItsSelfConvergenceEstimateBracketsItsTrueError) {
  for (const char* name : {"spring", "spring-damped-under", "kepler-circular", "kepler-eccentric"}) {
    const Problem p = make_problem(name);
    for (Real tau : {1e-12, 1e-13, 1e-14, 1e-15, 1e-16}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(tau));
      const ProblemReference r = extended(p, tau, true);
      ASSERT_TRUE(r.error.measured()) << r.error.method;
      const Real truth = true_error(p, r);
      EXPECT_LE(r.error.position, 10 * truth);
      EXPECT_GE(r.error.position, truth / 10);
    }
  }
}

// A closed form's own error is its double evaluation against its long
// double one: on the eccentric orbit over 10 periods the double Kepler
// solve errs by 3e-14 of L (measured), far more than a constant 1e-14 would say.
TEST(ReferenceError, AClosedFormIsMeasuredAgainstItsLongDoubleEvaluation) {
  const Problem p = make_problem("kepler-eccentric");
  const ProblemReference r = solve_problem_reference(p, ten_periods(p), {.name = "closed-form", .measure_error = true});
  ASSERT_TRUE(r.error.measured());
  EXPECT_EQ(r.error.method, "closed form in double against long double");
  EXPECT_NEAR(r.error.position, true_error(p, r), 1e-18);
  EXPECT_GT(r.error.position, 1e-14);
  EXPECT_LT(r.error.position, 1e-13);
}

}  // namespace
}  // namespace odeval

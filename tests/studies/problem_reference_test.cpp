// Which reference a study solves when none is named, and how its own error
// is measured: the closed form where there is one (its double evaluation
// against its long double one), else rkf78-long-double on a non-stiff
// problem (self-convergence) and gsl-rk8pd on a stiff one (against
// rkf78-long-double).
#include <odeval/core/integrate.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/references/reference_error.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace odeval {

using references::default_reference;
using references::output_times;
using references::ProblemReference;
using references::reference_error_plan;
using references::solve_problem_reference;
namespace {

std::vector<Real> convergence_times(const Problem& p) {
  return output_times(p.t0, p.t0 + p.run.t_end, p.run.output_interval);
}

TEST(ProblemReference, OutputTimesCountTheIntervalsByTheDriversRule) {
  // 1 - 2e-10 is 4 - 8e-10 intervals of 0.25: a multiple by plan_steps' rule
  // (to 1e-9 of a step), which the convergence study's span check and step
  // counts use, so the last output time is the span's end, 4 x 0.25.
  const Real t_end = 1 - 2e-10;
  ASSERT_EQ(plan_steps(0, t_end, 0.25).miss, 0);
  ASSERT_EQ(dividing_steps(t_end, 0.25), 4);
  const std::vector<Real> times = output_times(0, t_end, 0.25);
  ASSERT_EQ(times.size(), 4U);
  EXPECT_EQ(times.back(), 1.0);
  // Not a multiple: the whole intervals before the end.
  EXPECT_EQ(output_times(0, 1.1, 0.25).size(), 4U);
  EXPECT_EQ(dividing_steps(1.1, 0.25), 0);
  EXPECT_TRUE(output_times(0, 0.2, 0.25).empty());
}

TEST(ProblemReference, TheDefaultIsTheClosedFormElseTheExtendedReferenceElseRk8pdOnStiffProblems) {
  EXPECT_EQ(default_reference(make_problem("spring")), "closed-form");
  EXPECT_EQ(default_reference(make_problem("kepler-eccentric")), "closed-form");
  for (const char* name : {"figure-eight", "outer-solar-system", "spring-pair"}) {
    const Problem p = make_problem(name);
    ASSERT_EQ(p.stiffness, Stiffness::nonstiff) << name;
    EXPECT_EQ(default_reference(p), "rkf78-long-double") << name;
  }
  for (const char* name : {"rope", "cloth", "cloth-stiff", "spring-stiff-chain"}) {
    const Problem p = make_problem(name);
    ASSERT_EQ(p.stiffness, Stiffness::stiff) << name;
    EXPECT_EQ(default_reference(p), "gsl-rk8pd") << name;
  }
}

TEST(ProblemReference, EachKindOfReferenceSaysHowItsErrorWasMeasured) {
  const Problem spring = make_problem("spring");
  const ProblemReference closed =
      solve_problem_reference(spring, convergence_times(spring), {.name = "closed-form", .measure_error = true});
  EXPECT_EQ(closed.error.method, "closed form in double against long double");
  // The double evaluation of a sine and a cosine: a few ulp of the
  // coordinates (|x| <= 10.5 on the spring, L = 0.5), never exactly 0 over 80
  // output times, never as large as 1e-13.
  EXPECT_GT(closed.error.position, 0);
  EXPECT_LT(closed.error.position, 1e-13);

  const Problem orbit = make_problem("figure-eight");
  const ProblemReference extended = solve_problem_reference(orbit, convergence_times(orbit), {.measure_error = true});
  ASSERT_TRUE(extended.ok()) << extended.failure;
  EXPECT_EQ(extended.name, "rkf78-long-double");
  EXPECT_EQ(extended.error.method, "self-convergence: rkf78-long-double at 1e-16 against 1e-19");
  EXPECT_LT(extended.error.position, 1e-13);

  const Problem chain = make_problem("spring-stiff-chain");
  const ProblemReference rk8pd = solve_problem_reference(chain, convergence_times(chain), {.measure_error = true});
  ASSERT_TRUE(rk8pd.ok()) << rk8pd.failure;
  EXPECT_EQ(rk8pd.name, "gsl-rk8pd");
  EXPECT_EQ(rk8pd.error.method, "against rkf78-long-double at 1e-16");
  // rk8pd at 1e-13 on the chain: measured 8.9e-14 of L, far below the
  // smallest error fitted on its ladder (1.8e-10 of L).
  EXPECT_LT(rk8pd.error.position, 1e-12);
}

TEST(ProblemReference, ADoubleSolverIsMeasuredBySelfConvergenceOnlyAtLooseTolerances) {
  // A problem whose closed form is code only (no long double evaluation)
  // and a reference asked for by name: its forces are the core's, so the
  // measurement is against rkf78-long-double whatever the tolerance.
  const Problem p = make_problem("spring-pair");
  EXPECT_EQ(reference_error_plan(p, "gsl-rk8pd", {}), "against rkf78-long-double at 1e-16");
  EXPECT_EQ(reference_error_plan(p, "rkf78-long-double", {}), "self-convergence at 1e-19");
  EXPECT_EQ(reference_error_plan(p, "rkf78-long-double", {.tolerance = 1e-13}), "self-convergence at 1e-16");
}

}  // namespace
}  // namespace odeval

// Which reference a study solves when none is named, and its second opinion:
// the closed form where there is one, else GSL rk8pd, stiff problems
// included; rk8pd is checked against CVODE BDF on a stiff problem and CVODE
// Adams on the others.
#include <odeval/problems/catalog.hpp>
#include <odeval/studies/problem_reference.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace odeval {
namespace {

TEST(ProblemReference, TheDefaultIsTheClosedFormElseRk8pdAndTheSecondOfAnotherFamily) {
  const Problem spring = make_problem("spring");
  EXPECT_EQ(default_reference(spring), "closed-form");
  EXPECT_EQ(second_reference(spring, "closed-form"), "gsl-rk8pd");

  const Problem orbit = make_problem("figure-eight");
  ASSERT_EQ(orbit.stiffness, Stiffness::nonstiff);
  EXPECT_EQ(default_reference(orbit), "gsl-rk8pd");
  EXPECT_EQ(second_reference(orbit, "gsl-rk8pd"), "cvode-adams");

  for (const char* name : {"rope", "cloth", "cloth-stiff", "spring-stiff-chain"}) {
    SCOPED_TRACE(name);
    const Problem p = make_problem(name);
    ASSERT_EQ(p.stiffness, Stiffness::stiff);
    EXPECT_EQ(default_reference(p), "gsl-rk8pd");
    EXPECT_EQ(second_reference(p, "gsl-rk8pd"), "cvode-bdf");
    // A reference named by the user keeps rk8pd as its second opinion.
    EXPECT_EQ(second_reference(p, "cvode-bdf"), "gsl-rk8pd");
  }
}

// The stiff chain's convergence outputs: rk8pd at its default 1e-13 against
// CVODE BDF at 1e-14, the pair the study reports.
TEST(ProblemReference, OnTheStiffChainRk8pdAgreesWithCvodeBdf) {
  const Problem p = make_problem("spring-stiff-chain");
  const std::vector<Real> times = output_times(p.t0, p.t0 + p.run.t_end, p.run.output_interval);
  const ProblemReference r = solve_problem_reference(p, times, ReferenceRequest{"", true, 0, 0});
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.name, "gsl-rk8pd");
  EXPECT_EQ(r.second_name, "cvode-bdf");
  // Measured 5.3e-13 of L, far below the smallest error fitted on the
  // chain's ladder (1.8e-10 of L).
  EXPECT_LT(r.agreement, 1e-11);
  EXPECT_EQ(r.resolution, r.agreement);
}

}  // namespace
}  // namespace odeval

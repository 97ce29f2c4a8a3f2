// The catalog: names, lookup, versions, the closed-form adapter and the
// statistics every numerical reference reports.

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <set>

namespace odeval::testing {
namespace {

TEST(Catalog, ListsTheSixNumericalReferences) {
  std::set<std::string> names;
  for (const auto& entry : reference_catalog()) {
    names.insert(std::string(entry.name));
    EXPECT_FALSE(entry.summary.empty());
    EXPECT_EQ(entry.make({})->name(), entry.name);
  }
  EXPECT_EQ(names, (std::set<std::string>{"cvode-adams", "cvode-bdf", "gsl-rk8pd", "gsl-rkf45", "gsl-msbdf",
                                          "rkf78-long-double"}));
  EXPECT_EQ(reference_names(), "cvode-adams, cvode-bdf, gsl-rk8pd, gsl-rkf45, gsl-msbdf, rkf78-long-double");
}

TEST(Catalog, UnknownNameListsTheValidOnes) {
  try {
    (void)make_reference("cvode-rk4");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gsl-rk8pd"), std::string::npos) << e.what();
  }
}

TEST(Catalog, LibraryVersions) {
  const std::string v = reference_library_versions();
  EXPECT_EQ(v.rfind("SUNDIALS 6.", 0), 0u) << v;
  EXPECT_NE(v.find(", GSL 2."), std::string::npos) << v;
}

TEST(ClosedFormReference, EvaluatesTheExactSolutionAtEachTime) {
  const ExactProblem p = kepler(0.3, 2);
  const auto reference = make_closed_form_reference(p.exact);
  EXPECT_EQ(reference->name(), "closed-form");
  const std::vector<Real> times{0, 0.5, 7};
  const ReferenceSolution s = reference->solve(p.system, p.initial, 0, times);
  ASSERT_EQ(s.states.size(), 3u);
  EXPECT_EQ(s.times, times);
  EXPECT_EQ(s.states[2], p.exact(7));
  EXPECT_EQ(s.relative_tolerance, 0);
  EXPECT_EQ(s.statistics.steps, 0);
  EXPECT_THROW((void)make_closed_form_reference(nullptr), std::invalid_argument);
}

TEST(NumericalReferences, ReportTheInitialStateAtT0AndStatistics) {
  const ExactProblem p = spring_oscillator(1, 1, 0.3, 1, 0, 2);
  const std::vector<Real> times{0, 1, 2, 3};
  for (const auto& entry : reference_catalog()) {
    const ReferenceSolution s = entry.make({})->solve(p.system, p.initial, 0, times);
    ASSERT_EQ(s.states.size(), times.size()) << entry.name;
    EXPECT_EQ(s.states[0], p.initial) << entry.name;
    // The pinned particle 0 never moves.
    EXPECT_EQ(s.states[3].x().col(0), p.initial.x().col(0)) << entry.name;
    EXPECT_GT(s.statistics.steps, 0) << entry.name;
    EXPECT_GT(s.statistics.rhs_evaluations, s.statistics.steps) << entry.name;
    EXPECT_FALSE(s.settings.empty()) << entry.name;
  }
}

TEST(NumericalReferences, ImplicitOnesUseTheirJacobian) {
  const ExactProblem p = spring_oscillator(1, 1, 0.3, 1, 0, 2);
  const std::vector<Real> times{1, 2};
  for (const char* name : {"cvode-bdf", "gsl-msbdf"}) {
    const ReferenceSolution s = make_reference(name)->solve(p.system, p.initial, 0, times);
    EXPECT_GT(s.statistics.jacobian_evaluations, 0) << name;
    EXPECT_EQ(s.statistics.jacobian_storage, 12 * 12) << name;  // 2 particles: (6 N)^2 dense
  }
  const ReferenceSolution adams = make_reference("cvode-adams")->solve(p.system, p.initial, 0, times);
  EXPECT_EQ(adams.statistics.jacobian_evaluations, 0);
  EXPECT_EQ(adams.statistics.jacobian_storage, 0);
  EXPECT_GT(adams.statistics.nonlinear_iterations, 0);
}

// The linear algebra of the implicit references, counted: CVODE's Newton
// iteration with a direct solver solves once per iteration with the matrix of
// its last setup (a factorisation each), and evaluates a Jacobian at no more
// setups than it makes. With matrix-free SPGMR there is no setup, and CVODE
// skips the solve of an iteration whose residual is already within the
// Krylov tolerance: at most one solve per iteration. GSL msbdf counts only
// its Jacobians. (The seconds beside are measurements, not checked.)
TEST(NumericalReferences, CountTheirLinearAlgebra) {
  const ExactProblem p = spring_oscillator(1, 1, 0.3, 1, 0.2, 2);
  const std::vector<Real> times{1, 2};
  for (const char* solver : {"dense", "klu", "spgmr"}) {
    ReferenceOptions options;
    options.linear_solver = solver;
    const SolverStatistics s = make_reference("cvode-bdf", options)->solve(p.system, p.initial, 0, times).statistics;
    if (std::string(solver) == "spgmr") {
      EXPECT_LE(s.linear_solves, s.nonlinear_iterations);
      EXPECT_GT(s.linear_solves, 0);
      EXPECT_EQ(s.linear_setups, 0);
    } else {
      EXPECT_EQ(s.linear_solves, s.nonlinear_iterations) << solver;
      EXPECT_GT(s.linear_setups, 0) << solver;
      EXPECT_LE(s.jacobian_evaluations, s.linear_setups) << solver;
    }
  }
  const SolverStatistics msbdf = make_reference("gsl-msbdf")->solve(p.system, p.initial, 0, times).statistics;
  EXPECT_GT(msbdf.jacobian_evaluations, 0);
  EXPECT_EQ(msbdf.linear_setups, -1);  // not reported
  EXPECT_EQ(msbdf.linear_solves, -1);
  for (const char* name : {"cvode-adams", "gsl-rk8pd"}) {
    const SolverStatistics s = make_reference(name)->solve(p.system, p.initial, 0, times).statistics;
    EXPECT_EQ(s.linear_solves, 0) << name;
    EXPECT_EQ(s.linear_setups, 0) << name;
    EXPECT_EQ(s.rhs_evaluation_seconds, 0) << name;  // untimed: no linear algebra to weigh
  }
}

TEST(NumericalReferences, MaxOrderReachesCvode) {
  // BDF capped at order 1 (backward Euler) needs far more steps for the same
  // tolerance than the default variable order 1-5.
  const ExactProblem p = spring_oscillator(1, 1, 0.3, 1, 0, 1);
  ReferenceOptions options;
  options.relative_tolerance = 1e-6;
  options.absolute_tolerance = 1e-6;
  const std::vector<Real> times{p.span};
  const long free_order = make_reference("cvode-bdf", options)->solve(p.system, p.initial, 0, times).statistics.steps;
  options.max_order = 1;
  const ReferenceSolution capped = make_reference("cvode-bdf", options)->solve(p.system, p.initial, 0, times);
  EXPECT_GT(capped.statistics.steps, 5 * free_order);
  EXPECT_NE(capped.settings.find("max order 1"), std::string::npos) << capped.settings;
}

}  // namespace
}  // namespace odeval::testing

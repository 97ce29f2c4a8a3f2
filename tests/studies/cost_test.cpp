// The cost of a run in force-evaluation equivalents (docs/metrics.md, "Cost"):
// the arithmetic on given counts and times, the counts the implicit
// integrators report, and the advisor's cheapest integrator by work.
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_euler_linear.hpp>
#include <odeval/core/integrators/implicit_euler_linear_full.hpp>
#include <odeval/core/integrators/rk4.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/advice.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/cost.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/workprecision.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace odeval {

using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using runs::AdviceCase;
using runs::AdvicePoint;
using runs::AdviceResult;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::DriftCase;
using runs::DriftResult;
using runs::DriftSettings;
using runs::integrator_cost;
using runs::parse_advice_target;
using runs::reference_cost;
using runs::run_convergence;
using runs::run_drift;
using runs::run_workprecision;
using runs::RunCost;
using runs::WorkPrecisionSettings;
namespace {

// A force evaluation of 0.1 ms, the unit: a Jacobian evaluation of 0.2 ms
// costs 2, a factorisation of 0.3 ms 3, a solve of 0.05 ms half of one.
// 2 x 2 + 4 x 3 + 8 x 0.5 = 20 force evaluations of linear algebra; 30 with
// the run's 10 force evaluations.
TEST(RunCost, WeighsEachOperationByItsTimeAgainstAForceEvaluation) {
  LinearAlgebraWork w;
  w.jacobian_evaluations = 2;
  w.factorisations = 4;
  w.solves = 8;
  w.force_evaluation_seconds = 1e-4;
  w.jacobian_seconds = 2e-4;
  w.factorisation_seconds = 3e-4;
  w.solve_seconds = 5e-5;
  const RunCost c = integrator_cost(10, w);
  EXPECT_EQ(c.force_evaluations, 10);
  EXPECT_EQ(c.jacobian_evaluations, 2);
  EXPECT_EQ(c.factorisations, 4);
  EXPECT_EQ(c.linear_solves, 8);
  EXPECT_NEAR(c.jacobian_cost, 2, 1e-12);
  EXPECT_NEAR(c.factorisation_cost, 3, 1e-12);
  EXPECT_NEAR(c.solve_cost, 0.5, 1e-12);
  EXPECT_NEAR(c.linear_algebra, 20, 1e-12);
  EXPECT_NEAR(c.work, 30, 1e-12);
}

TEST(RunCost, AnExplicitMethodCostsItsForceEvaluations) {
  const RunCost c = integrator_cost(40, LinearAlgebraWork{});
  EXPECT_EQ(c.work, 40);
  EXPECT_FALSE(c.jacobian_evaluations);
  EXPECT_FALSE(c.factorisations);
  EXPECT_TRUE(std::isnan(c.solve_cost));
}

// GSL msbdf: Jacobians counted, factorisations and solves not (-1); the
// rest of its solve (its linear algebra) still weighs in.
TEST(RunCost, AReferenceWithoutFactorisationCountsStillPaysForThem) {
  SolverStatistics s;
  s.rhs_evaluations = 100;
  s.jacobian_evaluations = 5;
  s.linear_setups = -1;
  s.linear_solves = -1;
  s.rhs_evaluation_seconds = 1e-5;       // the unit
  s.jacobian_evaluation_seconds = 2e-5;  // 2 each
  s.linear_algebra_seconds = 2e-3;       // 200 in all
  const RunCost c = reference_cost(s);
  EXPECT_EQ(c.jacobian_evaluations, 5);
  EXPECT_FALSE(c.factorisations);
  EXPECT_FALSE(c.linear_solves);
  EXPECT_NEAR(c.jacobian_cost, 2, 1e-12);
  EXPECT_TRUE(std::isnan(c.factorisation_cost));
  EXPECT_NEAR(c.work, 100 + 10 + 200, 1e-9);
  const RunCost adams = reference_cost(SolverStatistics{.steps = 10, .rhs_evaluations = 25});
  EXPECT_EQ(adams.work, 25);
  EXPECT_FALSE(adams.jacobian_evaluations);
}

// On a tiny dense system each linearised step is one Jacobian, one dense LU
// and one solve, whichever Jacobian it takes; rk4 has none.
TEST(LinearAlgebraCounts, OneOfEachPerLinearisedStep) {
  Problem p = make_problem("spring-damped-under");
  for (auto* integrator : std::initializer_list<Integrator*>{new ImplicitEulerLinear, new ImplicitEulerLinearFull}) {
    std::unique_ptr<Integrator> owner(integrator);
    State s = p.initial;
    for (int k = 0; k < 7; ++k) integrator->step(p.system, s, k * 0.01, 0.01);
    const LinearAlgebraWork w = integrator->linear_algebra();
    EXPECT_EQ(w.jacobian_evaluations, 7u) << integrator->traits().name;
    EXPECT_EQ(w.factorisations, 7u) << integrator->traits().name;
    EXPECT_EQ(w.solves, 7u) << integrator->traits().name;
  }
  RungeKutta4 rk4;
  State s = p.initial;
  rk4.step(p.system, s, 0, 0.01);
  EXPECT_EQ(rk4.linear_algebra().solves, 0u);
  EXPECT_EQ(rk4.linear_algebra().jacobian_evaluations, 0u);
}

// A drift run (what an energy target of the advisor runs) counts the same
// linear algebra as a convergence run: one of each per linearised step.
TEST(LinearAlgebraCounts, DriftRunsCountTheirLinearAlgebra) {
  const Problem p = make_problem("spring-damped-under");
  DriftSettings s;
  s.dts = {0.05};
  s.t_end = p.t0 + 1;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("implicit-euler-linear")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const DriftCase& c = r.cases[0];
  EXPECT_EQ(c.steps, 20);
  EXPECT_EQ(c.linear_algebra.jacobian_evaluations, 20u);
  EXPECT_EQ(c.linear_algebra.factorisations, 20u);
  EXPECT_EQ(c.linear_algebra.solves, 20u);
}

// Newton with a kept matrix: a factorisation per Jacobian evaluation, a
// solve per iteration and more; never fewer solves than factorisations.
TEST(LinearAlgebraCounts, NewtonSolvesAtLeastOncePerFactorisation) {
  Problem p = make_problem("spring-damped-under");
  ImplicitEuler be;
  State s = p.initial;
  for (int k = 0; k < 30; ++k) be.step(p.system, s, k * 0.05, 0.05);
  const LinearAlgebraWork w = be.linear_algebra();
  EXPECT_EQ(w.jacobian_evaluations, be.jacobian_evaluations());
  EXPECT_EQ(w.factorisations, w.jacobian_evaluations);  // the dense LU is factored at each assembly
  EXPECT_GE(w.solves, 30u + w.factorisations);          // the predictor's and at least one Newton update a step
}

// The work-precision rows of the implicit integrators carry their counts;
// the explicit ones' are empty and their work is their force evaluations.
TEST(WorkPrecision, ImplicitRowsCountTheirLinearAlgebra) {
  const std::vector<Problem> problems = {make_problem("spring-damped-under")};
  const std::vector<IntegratorChoice> integrators = {builtin_integrator("rk4"),
                                                     builtin_integrator("implicit-euler-linear")};
  ConvergenceSettings cs;
  cs.levels = 3;
  const ConvergenceResult conv = run_convergence(problems, integrators, cs, RunControl{1});
  WorkPrecisionSettings ws;
  ws.reference_problems = {"none"};  // the integrators only
  const Table t = run_workprecision(problems, conv, ws, RunControl{1}).table;
  ASSERT_EQ(t.rows.size(), 6u);
  const auto cell = [&](const std::vector<Cell>& row, const char* name) { return row[column(t, name)]; };
  for (const auto& row : t.rows) {
    const auto f = std::get<std::int64_t>(cell(row, "force_evaluations"));
    const Real work = std::get<Real>(cell(row, "work"));
    if (std::get<std::string>(cell(row, "method")) == "rk4") {
      EXPECT_EQ(work, static_cast<Real>(f));
      EXPECT_TRUE(std::holds_alternative<std::monostate>(cell(row, "linear_solves")));
    } else {
      // One force evaluation, one Jacobian, one factorisation and one solve a step.
      EXPECT_EQ(std::get<std::int64_t>(cell(row, "jacobian_evaluations")), f);
      EXPECT_EQ(std::get<std::int64_t>(cell(row, "factorisations")), f);
      EXPECT_EQ(std::get<std::int64_t>(cell(row, "linear_solves")), f);
      EXPECT_GE(work, static_cast<Real>(f));
    }
  }
}

// The cheapest integrator is the one of least work, not of fewest force
// evaluations: an implicit method's linear solves count.
TEST(Advice, CheapestIsByWorkWithTheLinearAlgebraIncluded) {
  AdviceResult r;
  r.target = parse_advice_target("position=1e-3");
  const auto with = [](const char* name, std::uint64_t f, std::optional<LinearAlgebraWork> w) {
    AdviceCase c;
    c.problem = "spring";
    c.integrator = name;
    AdvicePoint pt;
    pt.dt = 0.01;
    pt.force_evaluations = f;
    pt.linear_algebra = w;
    c.points = {pt};
    c.recommended = 0;
    return c;
  };
  LinearAlgebraWork w;  // 50 evaluations, 100 more of linear algebra (50 factorisations of 2 each)
  w.jacobian_evaluations = w.factorisations = w.solves = 50;
  w.force_evaluation_seconds = 1e-5;
  w.factorisation_seconds = 2e-5;
  r.cases = {with("rk4", 100, std::nullopt), with("implicit-euler-linear", 50, w)};
  const Table t = r.table();
  const std::size_t cheapest = column(t, "cheapest"), work = column(t, "work");
  EXPECT_EQ(std::get<bool>(t.rows[0][cheapest]), true);
  EXPECT_EQ(std::get<bool>(t.rows[1][cheapest]), false);
  EXPECT_NEAR(std::get<Real>(t.rows[1][work]), 150, 1e-9);
}

}  // namespace
}  // namespace odeval

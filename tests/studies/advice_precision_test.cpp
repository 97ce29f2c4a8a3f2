// The dt advisor in float (docs/precision.md): above float's floor a target
// is answered as in double, with float runs; below it the answer is that the
// target is not reachable in float, with the smallest error the ladder found
// near the theory's optimum; and the double cases do not depend on whether
// float also ran.
#include <odeval/problems/catalog.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/advice.hpp>
#include <odeval/runs/convergence.hpp>

#include <gtest/gtest.h>

#include "support/precision_rows.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

using testing::rows_of;

using execution::builtin_integrator;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using references::output_times;
using references::ReferenceRequest;
using references::solve_problem_reference;
using runs::AdviceCase;
using runs::AdvicePoint;
using runs::AdviceResult;
using runs::AdviceSettings;
using runs::ConvergencePoint;
using runs::parse_advice_target;
using runs::Precision;
using runs::run_advice;
using runs::run_convergence_point;

namespace {

// `spring`'s parameters (k = m = 1, so w = 1; xi0 = 0.3, v0 = 0.4, rest 10,
// L = 0.5; outputs every 0.137 periods, ten of them), written here, not
// read from the problem.
constexpr double kXi0 = 0.3, kV0 = 0.4, kL = 0.5;
constexpr int kOutputs = 10;
const double kInterval = 0.137 * 2 * std::numbers::pi;

struct Optimum {
  double h, error;
};

// docs/precision.md's optimum for float velocity Verlet on the spring, from
// its terms: truncation C h^2, C the largest over the output times of the
// leading error (h w)^2 [(w t / 24)(-xi0 sin w t + (v0 / w) cos w t) +
// (v0 / 8 w) sin w t] / L h^2; rounding the random walk R sqrt(T / h) of one
// rounding of x (ulp(x) = 2^-20 in [8, 16)) a step, R = kappa ulp / (L
// sqrt 24), kappa = 1.28 the mean of a walk's maximum over the outputs in
// standard deviations at T. dE/dh = 0 gives h* = (R sqrt T / (2 p C))^(2 /
// (2p + 1)), E* = (2p + 1) C h*^p. The advisor's position error is the
// convergence study's (the maximum over the output times over the same
// span), so this is its optimum too.
Optimum velocity_verlet_float_optimum() {
  double c = 0;
  for (int j = 0; j <= kOutputs; ++j) {
    const double t = j * kInterval;
    c = std::max(c, std::abs((t / 24) * (-kXi0 * std::sin(t) + kV0 * std::cos(t)) + (kV0 / 8) * std::sin(t)) / kL);
  }
  const double span = kOutputs * kInterval;
  const double r = 1.28 * std::ldexp(1.0, -20) / (kL * std::sqrt(24.0));
  const double p = 2;
  const double h = std::pow(r * std::sqrt(span) / (2 * p * c), 2 / (2 * p + 1));
  return {h, (2 * p + 1) * c * std::pow(h, p)};
}

AdviceResult advise(const std::string& integrator, const std::string& target, std::vector<Precision> precisions) {
  AdviceSettings s;
  s.target = parse_advice_target(target);
  s.precisions = std::move(precisions);
  return run_advice({make_problem("spring")}, {builtin_integrator(integrator)}, s, RunControl{1});
}

TEST(AdvicePrecision, TheTheorysOptimumIsDocsPrecisionMds) {
  // The derivation above against the page's figures (E* 2.75e-5 at h* 4.43e-3).
  const Optimum o = velocity_verlet_float_optimum();
  EXPECT_NEAR(o.h, 4.43e-3, 0.01e-3);
  EXPECT_NEAR(o.error, 2.75e-5, 0.01e-5);
  EXPECT_NEAR(make_problem("spring").run.output_interval, kInterval, 1e-12);
}

TEST(AdvicePrecision, BelowFloatsFloorTheTargetIsNotReachableAndTheBestIsNearTheOptimum) {
  const Optimum o = velocity_verlet_float_optimum();
  const AdviceResult r = advise("velocity-verlet", "position=1e-6", {Precision::float_precision});
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.cases.size(), 1u);
  const AdviceCase& c = r.cases[0];
  SCOPED_TRACE(c.status);
  EXPECT_EQ(c.precision, Precision::float_precision);
  EXPECT_EQ(c.status_code, "not_reachable_in_float");
  EXPECT_EQ(c.recommendation(), nullptr);
  const AdvicePoint* best = c.best();
  ASSERT_NE(best, nullptr);
  EXPECT_GT(best->error, o.error / 3);
  EXPECT_LT(best->error, o.error * 3);
  EXPECT_GT(best->dt, o.h / 2.5);
  EXPECT_LT(best->dt, o.h * 2.5);
  EXPECT_EQ(c.status.rfind("not reachable in float; the best is ", 0), 0u);
  // The search stopped at the floor: its two finest runs both measured more
  // than the best, and it went no finer (the step limit is 1e7 steps, 2^20
  // times finer than the ladder's first dt).
  ASSERT_GE(c.points.size(), 3u);
  std::vector<AdvicePoint> by_dt = c.points;
  std::sort(by_dt.begin(), by_dt.end(), [](const auto& a, const auto& b) { return a.dt > b.dt; });
  EXPECT_GT(by_dt.end()[-1].error, best->error);
  EXPECT_GT(by_dt.end()[-2].error, best->error);
  EXPECT_GT(by_dt.back().dt, o.h / 16);

  const Table t = r.table();
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "precision")]), "float");
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "status_code")]), "not_reachable_in_float");
  EXPECT_EQ(std::get<Real>(t.rows[0][column(t, "best_error")]), best->error);
  EXPECT_EQ(std::get<Real>(t.rows[0][column(t, "dt_of_best_error")]), best->dt);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[0][column(t, "dt")]));
}

TEST(AdvicePrecision, AboveFloatsFloorTheTargetIsMetByAFloatRun) {
  const Problem p = make_problem("spring");
  const AdviceResult r = advise("velocity-verlet", "position=1e-3", {Precision::float_precision});
  ASSERT_EQ(r.cases.size(), 1u);
  const AdviceCase& c = r.cases[0];
  SCOPED_TRACE(c.status);
  EXPECT_EQ(c.status_code, "fit_held");
  const AdvicePoint* rec = c.recommendation();
  ASSERT_NE(rec, nullptr);
  EXPECT_LE(rec->error, 1e-3);
  // The same float run, measured again outside the advisor, bit for bit;
  // and not the double run (whose error at that dt differs).
  const auto ref = solve_problem_reference(p, output_times(p.t0, p.run.t_end, p.run.output_interval),
                                           ReferenceRequest{.measure_error = true});
  ASSERT_TRUE(ref.ok()) << ref.failure;
  const ConvergencePoint in_float = run_convergence_point(p, builtin_integrator("velocity-verlet"), rec->dt, ref, {},
                                                          nullptr, Precision::float_precision);
  const ConvergencePoint in_double = run_convergence_point(p, builtin_integrator("velocity-verlet"), rec->dt, ref);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(in_float.error_position), std::bit_cast<std::uint64_t>(rec->error));
  EXPECT_NE(in_float.error_position, in_double.error_position);
  EXPECT_LE(in_float.error_position, 1e-3);
}

TEST(AdvicePrecision, FloatAdviceIsTheSameBitsRunAfterRun) {
  const std::vector<Problem> problems = {make_problem("spring")};
  const std::vector<execution::IntegratorChoice> integrators = {builtin_integrator("velocity-verlet"),
                                                                builtin_integrator("rk4")};
  AdviceSettings s;
  s.target = parse_advice_target("position=1e-6");
  s.precisions = {Precision::float_precision};
  const AdviceResult one = run_advice(problems, integrators, s, RunControl{1});
  const AdviceResult two = run_advice(problems, integrators, s, RunControl{2});
  EXPECT_EQ(rows_of(one.table(), "float"), rows_of(two.table(), "float"));
  EXPECT_EQ(rows_of(one.points_table(), "float"), rows_of(two.points_table(), "float"));
  EXPECT_EQ(one.table().rows.size(), 2u);
}

TEST(AdvicePrecision, DoubleRowsDoNotDependOnWhetherFloatAlsoRan) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("kepler-eccentric")};
  const std::vector<execution::IntegratorChoice> integrators = {builtin_integrator("velocity-verlet"),
                                                                builtin_integrator("rk4")};
  AdviceSettings s;
  s.target = parse_advice_target("position=1e-3");
  const AdviceResult alone = run_advice(problems, integrators, s, RunControl{2});
  s.precisions = {Precision::double_precision, Precision::float_precision};
  const AdviceResult both = run_advice(problems, integrators, s, RunControl{2});
  ASSERT_EQ(both.cases.size(), 2 * alone.cases.size());
  EXPECT_EQ(rows_of(alone.table(), "double"), rows_of(both.table(), "double"));
  EXPECT_EQ(rows_of(alone.points_table(), "double"), rows_of(both.points_table(), "double"));
  EXPECT_EQ(rows_of(both.table(), "float").size(), alone.cases.size());
  // Double only: the case indices of the run without precisions.
  for (std::size_t c = 0; c < alone.cases.size(); ++c) EXPECT_EQ(alone.cases[c].case_index, std::int64_t(c));
  // With both, the double cases keep those indices and the float cases follow.
  for (std::size_t c = 0; c < both.cases.size(); ++c) {
    EXPECT_EQ(both.cases[c].case_index, std::int64_t(c));
    EXPECT_EQ(both.cases[c].precision,
              c < alone.cases.size() ? Precision::double_precision : Precision::float_precision);
  }
}

TEST(AdvicePrecision, FloatIsRefusedForAMethodWithoutAFloatForm) {
  AdviceSettings s;
  s.target = parse_advice_target("position=1e-3");
  s.precisions = {Precision::float_precision};
  try {
    (void)run_advice({make_problem("spring")}, {builtin_integrator("rk4"), builtin_integrator("implicit-euler")}, s,
                     RunControl{1});
    ADD_FAILURE() << "implicit-euler in float was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no float form of implicit-euler"), std::string::npos) << e.what();
  }
}

// An energy target in float is answered by drift runs in float. Symplectic
// Euler on the spring: its exact invariant bounds |E - E0| / E_s by
// (h w / 2) / (1 - h w / 2) (0.0526 at h w = 0.1), and float's rounding walk
// of the energy over the span is about 1e-4 of E_s (docs/precision.md), so a
// target of 0.03 is met near h w = 0.06 in float as in double, by runs whose
// errors differ in their rounding.
TEST(AdvicePrecision, AnEnergyTargetInFloatIsMetByFloatDriftRuns) {
  AdviceSettings s;
  s.target = parse_advice_target("energy=3e-2");
  s.precisions = {Precision::double_precision, Precision::float_precision};
  const AdviceResult r =
      run_advice({make_problem("spring")}, {builtin_integrator("symplectic-euler")}, s, RunControl{2});
  ASSERT_EQ(r.cases.size(), 2u);
  const auto& d = r.cases[0];
  const auto& f = r.cases[1];
  ASSERT_EQ(f.precision, Precision::float_precision);
  ASSERT_FALSE(f.points.empty());
  bool differs = false;
  for (std::size_t k = 0; k < std::min(d.points.size(), f.points.size()); ++k) {
    if (d.points[k].dt == f.points[k].dt && d.points[k].error != f.points[k].error) differs = true;
  }
  EXPECT_TRUE(differs) << "the float case must have stepped in float";
  const Table t = r.table();
  const std::size_t dt = column(t, "dt"), code = column(t, "status_code");
  for (const auto& row : t.rows) {
    ASSERT_TRUE(std::holds_alternative<Real>(row[dt])) << std::get<std::string>(row[code]);
    const Real h = std::get<Real>(row[dt]);
    // The bound (h / 2) / (1 - h / 2) meets 0.03 at h = 0.0583; the largest
    // error over the sampled span is a little below the bound.
    EXPECT_GT(h, 0.03);
    EXPECT_LT(h, 0.0583 * 1.5);
  }
}

}  // namespace
}  // namespace odeval

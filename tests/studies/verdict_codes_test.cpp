// The verdict codes beside the sentences (docs/outputs.md): each code family
// on cases built to reach several of its codes, checked in the table a
// program reads.
#include <odeval/core/integrators/explicit_euler.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/fit.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

namespace odeval {

using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using runs::ConvergenceCase;
using runs::ConvergencePoint;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::DriftClass;
using runs::DriftSettings;
using runs::expected_drift_class;
using runs::run_convergence;
using runs::run_drift;
using runs::run_stability;
using runs::stability_verdict;
using runs::StabilityCase;
using runs::StabilitySettings;
using runs::theory_tolerance;
namespace {

// Deliberately wrong: explicit Euler claiming second order.
class EulerClaimingTwo final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"euler-claiming-two", 2, 2, false}; }
  void step(const ParticleSystem& system, State& s, Real t, Real h) override { euler_.step(system, s, t, h); }

 private:
  ExplicitEuler euler_;
};

// A method whose fifth step fails, as a Newton iteration that does not converge.
class FailsAtTheFifthStep final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"fails-at-the-fifth-step", 1, 1, false}; }
  void reset() override { steps_ = 0; }
  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    if (++steps_ == 5) throw StepFailure("fails-at-the-fifth-step: step from t = " + std::to_string(t) + " failed", t);
    euler_.step(system, s, t, h);
  }

 private:
  ExplicitEuler euler_;
  int steps_ = 0;
};

template <class I>
IntegratorChoice choice_of(const std::string& name) {
  return {name, [] { return std::make_unique<I>(); }};
}

std::string text(const Table& t, std::size_t row, const std::string& name) {
  const Cell& cell = t.rows.at(row)[column(t, name)];
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  return "(not text)";
}

// The code of every row, by integrator.
std::map<std::string, std::string> codes(const Table& t, const std::string& name) {
  std::map<std::string, std::string> out;
  for (std::size_t k = 0; k < t.rows.size(); ++k) out[text(t, k, "integrator")] = text(t, k, name);
  return out;
}

TEST(VerdictCodes, ConvergenceCodesFollowTheFit) {
  // Velocity Verlet on the spring: second order as theory; the wrong method:
  // first order where it claims two; velocity Verlet on free fall: exact.
  const ConvergenceSettings s;
  const ConvergenceResult spring = run_convergence(
      {make_problem("spring")},
      {builtin_integrator("velocity-verlet"), choice_of<EulerClaimingTwo>("euler-claiming-two")}, s, RunControl{1});
  const Table t = spring.fits_table();
  EXPECT_EQ(codes(t, "verdict_code"),
            (std::map<std::string, std::string>{{"velocity-verlet", "as_theory"}, {"euler-claiming-two", "differs"}}));
  EXPECT_EQ(text(t, 1, "verdict"), "DIFFERS from theory");
  EXPECT_EQ(codes(t, "adequacy_code"),
            (std::map<std::string, std::string>{{"velocity-verlet", "adequate"}, {"euler-claiming-two", "adequate"}}));

  const ConvergenceResult fall =
      run_convergence({make_problem("free-fall")}, {builtin_integrator("velocity-verlet")}, s, RunControl{1});
  EXPECT_EQ(text(fall.fits_table(), 0, "verdict_code"), "exact_to_rounding");

  // Explicit Euler at steps far too coarse for the spring (h w = 0.86 and
  // 0.43): every error above 5% of the scale, no asymptotic range.
  ConvergenceSettings coarse;
  coarse.dt_max = make_problem("spring").run.output_interval;
  coarse.levels = 2;
  const ConvergenceResult far =
      run_convergence({make_problem("spring")}, {builtin_integrator("explicit-euler")}, coarse, RunControl{1});
  EXPECT_EQ(text(far.fits_table(), 0, "verdict_code"), "no_asymptotic_range");
  EXPECT_EQ(text(far.fits_table(), 0, "verdict"), "no asymptotic range");
}

TEST(VerdictCodes, AFailedReferenceIsNotMeasured) {
  ConvergenceSettings s;
  s.reference = "cvode-adams";
  s.reference_max_steps = 2;
  const ConvergenceResult r =
      run_convergence({make_problem("kepler-eccentric")}, {builtin_integrator("rk4")}, s, RunControl{1});
  const Table t = r.fits_table();
  EXPECT_EQ(text(t, 0, "verdict_code"), "not_measured");
  EXPECT_EQ(text(t, 0, "adequacy_code"), "reference_failed");
}

// A ladder whose errors all lie within 100 times the reference's (a reference
// of error 1e-4 against errors of 1e-3 and below), and one whose reference
// error is unknown.
TEST(VerdictCodes, ErrorsTheReferenceCannotResolveAreBelowIt) {
  ConvergenceCase c;
  c.problem = "spring";
  c.integrator = "velocity-verlet";
  c.expected_order = 2;
  for (const Real dt : {0.1, 0.05, 0.025, 0.0125}) {
    ConvergencePoint pt;
    pt.dt = dt;
    pt.error_position = pt.error_velocity = 0.1 * dt * dt;
    c.points.push_back(pt);
  }
  std::vector<runs::LadderPoint> ladder;
  for (const auto& pt : c.points) ladder.push_back({pt.dt, pt.error_position});
  runs::OrderFitRule rule;
  rule.reference_floor = 100 * 1e-4;
  c.fit_position = c.fit_velocity = runs::fit_order(ladder, rule);
  references::ProblemReference loose;
  loose.name = "closed-form";
  loose.error.position = loose.error.velocity = 1e-4;
  loose.error.method = "against a looser one";
  c.reference = std::make_shared<const references::ProblemReference>(loose);
  ConvergenceResult r;
  r.cases.push_back(c);
  references::ProblemReference unknown = loose;
  unknown.error = {};
  unknown.error.method = "not measured: none asked for";
  c.reference = std::make_shared<const references::ProblemReference>(unknown);
  c.fit_position = c.fit_velocity = runs::fit_order(ladder);
  r.cases.push_back(c);
  const Table t = r.fits_table();
  EXPECT_EQ(text(t, 0, "verdict_code"), "below_reference");
  EXPECT_EQ(text(t, 0, "adequacy_code"), "inadequate");
  EXPECT_EQ(text(t, 0, "adequacy").rfind("INADEQUATE", 0), 0U);
  EXPECT_EQ(text(t, 1, "verdict_code"), "as_theory");
  EXPECT_EQ(text(t, 1, "adequacy_code"), "unmeasured");
}

TEST(VerdictCodes, StabilityCodesCompareTheLimitWithTheoryToWhatTheSearchResolves) {
  // The bisection's 0.1% plus the 1% grid below it.
  const Real tol = theory_tolerance(StabilitySettings{});
  EXPECT_NEAR(tol, 0.011, 1e-15);
  StabilityCase c;
  c.largest_stable_dt = c.bisected_dt = 1;
  EXPECT_STREQ(stability_verdict(c, tol), "no_theory");
  c.theoretical_dt = 1 / (1 + 0.9 * tol);
  EXPECT_STREQ(stability_verdict(c, tol), "as_theory");
  c.theoretical_dt = 1 / (1 - 0.9 * tol);
  EXPECT_STREQ(stability_verdict(c, tol), "as_theory");
  c.theoretical_dt = 1 / (1 + 1.1 * tol);
  EXPECT_STREQ(stability_verdict(c, tol), "above_theory");
  c.theoretical_dt = 1 / (1 - 1.1 * tol);
  EXPECT_STREQ(stability_verdict(c, tol), "below_theory");
  c.search_end_stable = true;
  EXPECT_STREQ(stability_verdict(c, tol), "no_limit_found");
  c.largest_stable_dt = 0.5;  // an instability found below the search's end: a limit
  EXPECT_STREQ(stability_verdict(c, tol), "below_theory");
  c.largest_stable_dt.reset();
  EXPECT_STREQ(stability_verdict(c, tol), "unstable");
  c.bisected = false;
  EXPECT_STREQ(stability_verdict(c, tol), "not_bisected");
}

TEST(VerdictCodes, StabilityCodesOnTheSpring) {
  // Over 30 periods: Verlet's limit is 2 / w; explicit Euler has none; the
  // A-stable backward Euler is stable up to the search's end.
  StabilitySettings s;
  s.periods = 30;
  const auto r = run_stability({make_problem("spring")},
                               {builtin_integrator("velocity-verlet"), builtin_integrator("explicit-euler"),
                                builtin_integrator("implicit-euler")},
                               s, RunControl{2});
  const Table t = r.table();
  EXPECT_EQ(codes(t, "verdict_code"), (std::map<std::string, std::string>{{"velocity-verlet", "as_theory"},
                                                                          {"explicit-euler", "unstable"},
                                                                          {"implicit-euler", "no_limit_found"}}));
  ASSERT_TRUE(r.cases[0].largest_stable_dt && r.cases[0].theoretical_dt);
  EXPECT_LE(std::abs(*r.cases[0].largest_stable_dt / *r.cases[0].theoretical_dt - 1), r.tolerance);
  // The search's end: the first doubling of T/10 at or past the span.
  ASSERT_TRUE(r.cases[2].largest_stable_dt);
  EXPECT_GE(*r.cases[2].largest_stable_dt * 1.001, r.cases[2].span);
}

TEST(VerdictCodes, ExpectedDriftClassesComeFromTheTraitsAndTheForces) {
  const Problem spring = make_problem("spring");
  const Problem kepler = make_problem("kepler-eccentric");
  const Problem damped = make_problem("spring-damped-under");
  const Problem driven = make_problem("spring-driven");
  const auto traits = [](const char* name) { return builtin_integrator(name).make()->traits(); };
  const Real span = 1885;
  // The spring's energy factors per step (docs/drift.md) at h w = 0.1: the
  // rates ln(1 + 0.01) / 0.1 and rk4's -(0.1)^6 / 72 / 0.1.
  EXPECT_EQ(expected_drift_class(spring, traits("symplectic-euler"), 0.0, span), DriftClass::bounded);
  EXPECT_EQ(expected_drift_class(spring, traits("explicit-euler"), std::log1p(0.01) / 0.1, span),
            DriftClass::exponential);
  EXPECT_EQ(expected_drift_class(spring, traits("implicit-euler"), -std::log1p(0.01) / 0.1, span),
            DriftClass::exponential);
  EXPECT_EQ(expected_drift_class(spring, traits("rk4"), -1e-6 / 72 / 0.1, span), DriftClass::secular);
  // Over a span where rk4's |r| span reaches 0.25 its loss is exponential too.
  EXPECT_EQ(expected_drift_class(spring, traits("rk4"), -1e-6 / 72 / 0.1, 0.3 * 72 / 1e-5), DriftClass::exponential);
  // No rate: the traits decide on a conservative problem.
  EXPECT_EQ(expected_drift_class(kepler, traits("velocity-verlet"), std::nullopt, span), DriftClass::bounded);
  EXPECT_EQ(expected_drift_class(kepler, traits("implicit-midpoint"), std::nullopt, span), DriftClass::bounded);
  EXPECT_EQ(expected_drift_class(kepler, traits("rk4"), std::nullopt, span), DriftClass::secular);
  EXPECT_EQ(expected_drift_class(kepler, traits("explicit-euler"), std::nullopt, span), std::nullopt);
  // A constant force alone: unbounded motion, no modified-energy bound. The
  // energy error is m g times the position error: g h t / 2 for the
  // first-order methods, symplectic or not; zero to rounding for those of
  // order 2 and more, exact on the parabola.
  const Problem fall = make_problem("free-fall");
  EXPECT_EQ(expected_drift_class(fall, traits("symplectic-euler"), std::nullopt, span), DriftClass::secular);
  EXPECT_EQ(expected_drift_class(fall, traits("explicit-euler"), std::nullopt, span), DriftClass::secular);
  EXPECT_EQ(expected_drift_class(fall, traits("velocity-verlet"), std::nullopt, span), DriftClass::bounded);
  EXPECT_EQ(expected_drift_class(fall, traits("rk4"), std::nullopt, span), DriftClass::bounded);
  // Damping or a drive: the budget, of which these theories say nothing.
  EXPECT_EQ(expected_drift_class(damped, traits("velocity-verlet"), std::nullopt, span), std::nullopt);
  EXPECT_EQ(expected_drift_class(driven, traits("symplectic-euler"), std::nullopt, span), std::nullopt);
}

TEST(VerdictCodes, DriftStatusAndExpectedClassInTheTable) {
  DriftSettings s;
  s.periods = 30;
  s.position_error = false;
  const auto r = run_drift({make_problem("spring")},
                           {builtin_integrator("velocity-verlet"), builtin_integrator("explicit-euler"),
                            choice_of<FailsAtTheFifthStep>("fails-at-the-fifth-step")},
                           s, RunControl{1});
  const Table t = r.summary_table();
  EXPECT_EQ(codes(t, "status_code"),
            (std::map<std::string, std::string>{
                {"velocity-verlet", "ok"}, {"explicit-euler", "diverged"}, {"fails-at-the-fifth-step", "failed"}}));
  EXPECT_EQ(text(t, 0, "expected_class"), "bounded");
  EXPECT_EQ(text(t, 1, "expected_class"), "exponential");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[2][column(t, "expected_class")]));
}

}  // namespace
}  // namespace odeval

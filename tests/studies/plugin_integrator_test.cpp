// Plugin integrators (studies/plugins/include/odeval/plugin.h) through the adapter: the
// same numbers and counts as odeval's own code, failures as results, and
// every unusable library refused with a message naming it.
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/jacobian_product.hpp>
#include <odeval/plugins/plugin_integrator.hpp>
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <string>

namespace odeval {

using execution::IntegratorChoice;
using plugins::load_plugin_integrator;
using plugins::PluginError;
namespace {

// The plugin files, from the build (tests/studies/CMakeLists.txt).
const std::string kLeapfrog = ODEVAL_TEST_PLUGIN_LEAPFROG;
const std::string kProbe = ODEVAL_TEST_PLUGIN_JACOBIAN_PROBE;
const std::string kFailingStep = ODEVAL_TEST_PLUGIN_FAILING_STEP;
const std::string kNanStep = ODEVAL_TEST_PLUGIN_NAN_STEP;
const std::string kNoSymbol = ODEVAL_TEST_PLUGIN_NO_SYMBOL;
const std::string kAbi99 = ODEVAL_TEST_PLUGIN_ABI_VERSION_99;
const std::string kNoStep = ODEVAL_TEST_PLUGIN_NO_STEP;
const std::string kFrozenClock = ODEVAL_TEST_PLUGIN_FROZEN_CLOCK;

auto keep_going = [](std::int64_t, Real, const State&) { return true; };

std::string load_error(const std::string& file) {
  try {
    (void)load_plugin_integrator(file);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(PluginIntegrator, LeapfrogPluginIsVelocityVerletBitForBitWithTheSameEvaluations) {
  const Problem p = make_problem("kepler-eccentric");
  const IntegratorChoice plugin = load_plugin_integrator(kLeapfrog);
  EXPECT_EQ(plugin.name, "leapfrog");
  auto ours = plugin.make();
  auto theirs = make_integrator("velocity-verlet");
  State a = p.initial, b = p.initial;
  (void)integrate(p.system, *ours, a, p.t0, 0.01, 500, keep_going);
  (void)integrate(p.system, *theirs, b, p.t0, 0.01, 500, keep_going);
  EXPECT_EQ(a, b);
  EXPECT_EQ(ours->force_evaluations(), theirs->force_evaluations());
  const IntegratorTraits t = ours->traits();
  EXPECT_EQ(t.name, "leapfrog");
  EXPECT_EQ(t.order, 2);
  EXPECT_EQ(t.order_velocity_dependent, 1);
  EXPECT_TRUE(t.symplectic);
}

TEST(PluginIntegrator, TheStepsTimeReachesTheForceOfADrivenProblem) {
  // spring-driven's force is F cos(W t + phi): the leapfrog plugin kicks at
  // t and t + h through the ABI, as velocity Verlet does in odeval, and a
  // plugin that kicks twice at t is leapfrog on the undriven spring only.
  const auto after = [](const std::string& problem, Integrator& integrator) {
    const Problem p = make_problem(problem);
    State s = p.initial;
    (void)integrate(p.system, integrator, s, p.t0 + 0.3, 0.05, 400, keep_going);
    return s;
  };
  auto leapfrog = load_plugin_integrator(kLeapfrog).make();
  auto frozen = load_plugin_integrator(kFrozenClock).make();
  auto verlet = make_integrator("velocity-verlet");
  EXPECT_EQ(after("spring-driven", *leapfrog), after("spring-driven", *verlet));
  EXPECT_EQ(after("spring", *frozen), after("spring", *verlet));
  const State wrong = after("spring-driven", *frozen);
  const State right = after("spring-driven", *verlet);
  EXPECT_GT((wrong.x() - right.x()).norm(), 1e-6);
}

TEST(PluginIntegrator, CallbacksGiveTheCountedAccelerationsAndTheJacobianProduct) {
  const Problem p = make_problem("spring-damped-under");  // damping: both Jacobian halves matter
  auto probe = load_plugin_integrator(kProbe).make();
  const Real h = 0.01;
  State s = p.initial;
  State expected = p.initial;
  for (int k = 0; k < 20; ++k) {
    const Real t = p.t0 + k * h;
    probe->step(p.system, s, t, h);
    // The probe's step written with odeval's functions: x += h v, v += h (a + K v).
    const Index n = expected.size();
    Matrix3X a(3, n), kv(3, n);
    p.system.accelerations(t, expected.x(), expected.v(), a);
    acceleration_jacobian_product(p.system, t, expected, expected.v(), Matrix3X::Zero(3, n), kv);
    expected.x() += h * expected.v();
    expected.v() += h * (a + kv);
  }
  EXPECT_EQ(s, expected);
  EXPECT_EQ(probe->force_evaluations(), 20u);
  EXPECT_EQ(probe->jacobian_evaluations(), 20u);
}

TEST(PluginIntegrator, EveryRunHasItsOwnStateAndTheLibraryOutlivesTheChoice) {
  const Problem p = make_problem("spring");
  std::unique_ptr<Integrator> first, second;
  {
    const IntegratorChoice choice = load_plugin_integrator(kLeapfrog);
    first = choice.make();
    second = choice.make();
  }  // the choice is gone; its integrators still hold the library
  State a = p.initial, b = p.initial;
  for (int k = 0; k < 10; ++k) {
    first->step(p.system, a, k * 0.1, 0.1);
    if (k % 2 == 0) second->step(p.system, b, k * 0.1, 0.1);  // interleaved, not sharing buffers
  }
  State c = p.initial;
  auto reference = make_integrator("velocity-verlet");
  for (int k = 0; k < 10; ++k) reference->step(p.system, c, k * 0.1, 0.1);
  EXPECT_EQ(a, c);
}

TEST(PluginIntegrator, ANonZeroStatusIsAStepFailureWithItsMessageAndTime) {
  const Problem p = make_problem("spring");
  auto failing = load_plugin_integrator(kFailingStep).make();
  State s = p.initial;
  const IntegrationOutcome out = integrate(p.system, *failing, s, 0, 0.25, 100, keep_going);
  EXPECT_TRUE(out.diverged);
  EXPECT_EQ(out.time, 1.0);
  EXPECT_NE(out.failure.find("failing-step: step from t = 1"), std::string::npos) << out.failure;
  EXPECT_NE(out.failure.find("status 7: the solver gave up"), std::string::npos) << out.failure;
}

TEST(PluginIntegrator, ANonFiniteStateIsADivergenceAtItsTime) {
  const Problem p = make_problem("spring");
  auto nan = load_plugin_integrator(kNanStep).make();
  State s = p.initial;
  const IntegrationOutcome out = integrate(p.system, *nan, s, 0, 0.25, 100, keep_going);
  EXPECT_TRUE(out.diverged);
  EXPECT_TRUE(out.failure.empty());
  EXPECT_EQ(out.time, 1.25);  // the step from t = 1 produced it
}

TEST(PluginIntegrator, UnusableLibrariesAreRefusedWithTheFileAndTheReason) {
  EXPECT_NE(load_error("/nonexistent/libnothing.so").find("/nonexistent/libnothing.so"), std::string::npos);
  EXPECT_EQ(load_error(kNoSymbol), kNoSymbol + ": no symbol odeval_plugin: not an odeval plugin");
  EXPECT_EQ(load_error(kAbi99), kAbi99 + ": plugin ABI version 99, this odeval supports 1");
  EXPECT_EQ(load_error(kNoStep), kNoStep + ": plugin 'stepless' has no step function");
}

}  // namespace
}  // namespace odeval

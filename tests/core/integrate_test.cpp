// The fixed-step driver: time bookkeeping, divergence, the catalog.
#include "support/systems.hpp"

#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace odeval {
namespace {

TEST(Integrate, TimeIsT0PlusKHNeverAnAccumulatedSum) {
  auto osc = testing::oscillator(1, 1, 1, 0.1, 0);
  auto integrator = make_integrator("symplectic-euler");
  const Real t0 = 0.3, h = 0.1;  // 0.1 is not a binary fraction: t += h drifts
  std::vector<Real> times;
  integrate(osc.system, *integrator, osc.state, t0, h, 1000, [&](std::int64_t k, Real t, const State&) {
    EXPECT_EQ(t, t0 + static_cast<Real>(k) * h);
    times.push_back(t);
    return true;
  });
  ASSERT_EQ(times.size(), 1001u);
  Real accumulated = t0;
  for (int k = 0; k < 1000; ++k) accumulated += h;
  EXPECT_NE(accumulated, times.back());  // the difference the driver avoids
  EXPECT_EQ(times.back(), t0 + 1000 * h);
}

TEST(Integrate, APlanLandsOnTheEndWhenHDividesTheSpanAndOtherwiseSaysByHowMuchItMisses) {
  // (1.3 - 0.3) / 0.1 is not exactly 10 in binary; it is 10 steps all the same.
  const StepPlan even = plan_steps(0.3, 1.3, 0.1);
  EXPECT_EQ(even.steps, 10);
  EXPECT_EQ(even.miss, 0);
  EXPECT_EQ(even.end, 0.3 + 10 * 0.1);
  EXPECT_NEAR(even.end, 1.3, 1e-15);
  // 0.3 into 1 goes 3.33 times: 3 steps, ending at 0.9, 0.1 short.
  const StepPlan short_of = plan_steps(0, 1, 0.3);
  EXPECT_EQ(short_of.steps, 3);
  EXPECT_EQ(short_of.end, 3 * 0.3);
  EXPECT_NEAR(short_of.miss, -0.1, 1e-15);
  // 0.4 into 1 goes 2.5 times: the nearest count rounds up, ending 0.2 past.
  const StepPlan past = plan_steps(0, 1, 0.4);
  EXPECT_EQ(past.steps, 3);
  EXPECT_NEAR(past.miss, 0.2, 1e-15);
  // The driver ends where the plan says.
  auto osc = testing::oscillator(1, 1, 1, 0.1, 0);
  auto integrator = make_integrator("velocity-verlet");
  const IntegrationOutcome out = integrate(osc.system, *integrator, osc.state, 0, 0.3, short_of.steps);
  EXPECT_EQ(out.time, short_of.end);
}

TEST(Integrate, StopsAndReportsTheTimeOfANonFiniteState) {
  // Explicit Euler on a very stiff spring at a huge step overflows quickly.
  auto osc = testing::oscillator(1e8, 1, 1, 0.5, 0);
  auto integrator = make_integrator("explicit-euler");
  const IntegrationOutcome out = integrate(osc.system, *integrator, osc.state, 0, 1.0, 100000);
  EXPECT_TRUE(out.diverged);
  EXPECT_LT(out.steps, 100000);
  EXPECT_EQ(out.time, static_cast<Real>(out.steps) * 1.0);
}

TEST(Integrate, ObserverCanStopTheRun) {
  auto osc = testing::oscillator(1, 1, 1, 0.1, 0);
  auto integrator = make_integrator("rk4");
  const auto out = integrate(osc.system, *integrator, osc.state, 0, 0.1, 100,
                             [](std::int64_t k, Real, const State&) { return k < 7; });
  EXPECT_TRUE(out.stopped);
  EXPECT_EQ(out.steps, 7);
}

TEST(Catalog, ListsEveryBuiltInIntegratorAndRejectsUnknownNames) {
  EXPECT_EQ(integrator_names(),
            "explicit-euler, symplectic-euler, symplectic-euler-x, velocity-verlet, rk4, forest-ruth, implicit-euler, "
            "implicit-midpoint, implicit-euler-linear, implicit-euler-linear-full, xpbd");
  try {
    (void)make_integrator("leapfrog");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown integrator 'leapfrog'; expected one of: explicit-euler, symplectic-euler, "
              "symplectic-euler-x, velocity-verlet, rk4, forest-ruth, implicit-euler, implicit-midpoint, "
              "implicit-euler-linear, implicit-euler-linear-full, xpbd");
  }
}

TEST(Catalog, TheoreticalOrdersAsDesigned) {
  // docs/integrators.md, written here independently of the code.
  const std::tuple<const char*, int, int, bool> theory[] = {{"explicit-euler", 1, 1, false},
                                                            {"symplectic-euler", 1, 1, true},
                                                            {"symplectic-euler-x", 1, 1, true},
                                                            {"velocity-verlet", 2, 1, true},
                                                            {"rk4", 4, 4, false},
                                                            {"forest-ruth", 4, 1, true}};
  for (auto [name, order, order_v, symplectic] : theory) {
    const IntegratorTraits t = make_integrator(name)->traits();
    EXPECT_EQ(t.order, order) << name;
    EXPECT_EQ(t.order_velocity_dependent, order_v) << name;
    EXPECT_EQ(t.symplectic, symplectic) << name;
  }
}

}  // namespace
}  // namespace odeval

// The default run settings of every problem meet docs/metrics.md: every
// ladder dt divides the output interval exactly, spans are not commensurate
// with the period, and the ladder resolves the fastest mode.
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <string_view>

namespace odeval {
namespace {

TEST(RunSettings, EveryLadderDtDividesTheOutputIntervalExactly) {
  for (const auto& e : problem_catalog()) {
    SCOPED_TRACE(std::string(e.name));
    const RunSettings run = e.make({}).run;
    ASSERT_GE(run.levels, 4);
    for (int k = 0; k < run.levels; ++k) {
      const Real dt = std::ldexp(run.dt_max, -k);
      // In binary floating point: no remainder, and the step count times dt
      // gives back the interval bit for bit.
      EXPECT_EQ(std::fmod(run.output_interval, dt), 0) << "level " << k;
      const Real steps = run.output_interval / dt;
      EXPECT_EQ(steps, std::round(steps)) << "level " << k;
      EXPECT_EQ(steps * dt, run.output_interval) << "level " << k;
    }
    // A whole number (>= 5) of output intervals, so that t_end is an output time.
    const Real outputs = run.t_end / run.output_interval;
    EXPECT_NEAR(outputs, std::round(outputs), 1e-12);
    EXPECT_GE(std::round(outputs), 5);
  }
}

TEST(RunSettings, SpansOfPeriodicProblemsAreNotCommensurateWithThePeriod) {
  const std::set<std::string> periodic = {
      "spring",           "spring-damped-under", "spring-pair",       "kepler-circular",
      "kepler-eccentric", "figure-eight",        "outer-solar-system"};
  for (const auto& name : periodic) {
    SCOPED_TRACE(name);
    const Problem p = make_problem(name);
    const Real periods = p.run.t_end / p.scales.time;
    const Real fraction = periods - std::floor(periods);
    EXPECT_GT(fraction, 0.2);
    EXPECT_LT(fraction, 0.8);
    EXPECT_GT(periods, 1);  // at least one period
    // Outputs at a non-trivial phase: no output time is a whole number of half periods.
    const Real phase = 2 * p.run.output_interval / p.scales.time;
    EXPECT_GT(std::abs(phase - std::round(phase)), 0.1);
  }
}

// cloth-stiff's ladder and drift step start at the frame time on purpose,
// far outside the explicit methods' stable range (stiff_problems_test.cpp
// checks its own ladder).
bool starts_at_the_frame_time(std::string_view name) { return name == "cloth-stiff"; }

TEST(RunSettings, LadderResolvesTheFastestModeAndStaysAboveRoundoff) {
  for (const auto& e : problem_catalog()) {
    const Problem p = e.make({});
    if (!p.max_frequency || starts_at_the_frame_time(e.name)) continue;
    SCOPED_TRACE(std::string(e.name));
    const Real w = *p.max_frequency;
    const Real coarse = p.run.dt_max * w;
    const Real fine = std::ldexp(p.run.dt_max, -(p.run.levels - 1)) * w;
    // Coarsest h w inside every method's stability region (forest-ruth: 1.57),
    // and in the asymptotic range of the first-order ones.
    EXPECT_LE(coarse, 0.3);
    EXPECT_GE(coarse, 0.1);
    // Finest h w: rk4's error (h w)^4 stays well above roundoff.
    EXPECT_GE(fine, 5e-4);
  }
}

TEST(RunSettings, DriftRunsAreLongButCheap) {
  for (const auto& e : problem_catalog()) {
    SCOPED_TRACE(std::string(e.name));
    const Problem p = e.make({});
    const Real steps = p.run.drift_t_end / p.run.drift_dt;
    EXPECT_GE(p.run.drift_t_end, 2 * p.scales.time);
    EXPECT_LE(steps, 100000);
    // Particle-steps bound the cost: well under a second for one run.
    EXPECT_LE(steps * static_cast<Real>(p.system.size()), 2e6);
    if (p.max_frequency && !starts_at_the_frame_time(e.name)) {
      EXPECT_LE(p.run.drift_dt * *p.max_frequency, 0.3);
    }
  }
}

}  // namespace
}  // namespace odeval

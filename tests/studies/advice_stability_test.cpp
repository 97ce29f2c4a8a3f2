// The dt advisor never recommends a dt above the contiguous stability
// limit, the largest dt below which every dt is stable: not the top of an
// island of stability above an unstable gap (forest-ruth on damped
// oscillators: stable on h w in [0, 1.6092] and [2.5126, 2.5990] at damping
// ratio 0.1, [0, 1.4211] and [1.4586, 1.7140] at 0.25). A loose energy
// target makes the fit ask for far more than the limit, so the cap decides.
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/scene.hpp>
#include <odeval/runs/advice.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

namespace odeval {

using execution::builtin_integrator;
using execution::RunControl;
using runs::AdviceCase;
using runs::AdvicePoint;
using runs::AdviceResult;
using runs::AdviceSettings;
using runs::parse_advice_target;
using runs::run_advice;
namespace {

void expect_recommendation_below_gap(const Problem& p, Real w, Real gap_start) {
  AdviceSettings s;
  s.target = parse_advice_target("energy=0.5");
  const AdviceResult r = run_advice({p}, {builtin_integrator("forest-ruth")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const AdviceCase& c = r.cases[0];
  SCOPED_TRACE(p.name + ": " + c.status);
  ASSERT_TRUE(c.stable_dt);
  // The cap is the contiguous limit: within the finite-span bound's few per
  // cent of the gap's start, never in the island.
  EXPECT_LT(*c.stable_dt * w, 1.05 * gap_start);
  const AdvicePoint* rec = c.recommendation();
  ASSERT_NE(rec, nullptr);
  EXPECT_LE(rec->dt, *c.stable_dt);
  EXPECT_LT(rec->dt * w, 1.05 * gap_start);
  EXPECT_FALSE(rec->diverged);
  // Every run the advisor made stayed at or below the cap.
  for (const AdvicePoint& pt : c.points) EXPECT_LE(pt.dt, *c.stable_dt);
}

TEST(AdviceStability, OnTheDampedSpringForestRuthIsNotAdvisedIntoTheIsland) {
  expect_recommendation_below_gap(make_problem("spring-damped-under"), 1, 1.609164674806);
}

TEST(AdviceStability, NorAtDampingRatioAQuarter) {
  expect_recommendation_below_gap(read_scene(ODEVAL_TEST_DATA_DIR "/spring-damped-quarter.json"), 2, 1.421142877797);
}

}  // namespace
}  // namespace odeval

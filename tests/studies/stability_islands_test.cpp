// The stability study's limit holds all the way down: forest-ruth on a
// damped oscillator is stable on h w in [0, 1.6092] and again on the island
// [2.5126, 2.5990] (Jury's conditions on its one-step map, derived
// independently); the study reports the first interval's end as the limit,
// the island beside it, and the linear limit from the map.
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/scene.hpp>
#include <odeval/runs/linear_step_map.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace odeval {

using execution::builtin_integrator;
using execution::RunControl;
using output::column;
using output::Table;
using runs::is_spring_problem;
using runs::linear_stability_limit;
using runs::LinearStepMap;
using runs::oscillator_stability_limit;
using runs::run_stability;
using runs::StabilityCase;
using runs::StabilitySettings;
namespace {

// Edges of rho <= 1 for forest-ruth on x'' = -w^2 x - 2 zeta w x', in h w:
// the roots of det M = 1 and |tr M| = 1 + det M of its 2 x 2 map.
constexpr Real kGapStartZeta01 = 1.609164674806, kIslandLowZeta01 = 2.512644895698, kIslandHighZeta01 = 2.5990204079;
constexpr Real kGapStartZeta025 = 1.421142877797, kIslandLowZeta025 = 1.458568086366,
               kIslandHighZeta025 = 1.713966979149;

Problem quarter_damped_scene() { return read_scene(ODEVAL_TEST_DATA_DIR "/spring-damped-quarter.json"); }

StabilitySettings runs_only() {
  StabilitySettings s;
  s.use_linear_map = false;
  return s;
}

// The contiguous limit lies at the gap's start, not in the island above it;
// the island has its own entry. `w` converts h w to dt.
void expect_limit_below_gap(const StabilityCase& c, Real w, Real gap_start, Real island_low, Real island_high) {
  SCOPED_TRACE(c.problem + " / " + c.integrator + " (" + c.resolution + ")");
  ASSERT_TRUE(c.largest_stable_dt);
  // Within the finite-span bound's few per cent of the gap's start, and below
  // its middle: a dt in the gap is unstable.
  EXPECT_GE(*c.largest_stable_dt * w, 0.97 * gap_start);
  EXPECT_LT(*c.largest_stable_dt * w, (gap_start + island_low) / 2);
  ASSERT_EQ(c.islands.size(), 1u);
  EXPECT_LE(c.islands[0].low * w, island_low * 1.02);
  EXPECT_GE(c.islands[0].high * w, island_high * 0.98);
  EXPECT_LE(c.islands[0].high * w, island_high * 1.02);
  ASSERT_TRUE(c.bisected_dt);
  EXPECT_EQ(c.islands[0].high, *c.bisected_dt);
}

TEST(StabilityIslands, ForestRuthOnTheDampedSpringStopsAtTheGapAndReportsTheIsland) {
  const auto r =
      run_stability({make_problem("spring-damped-under")}, {builtin_integrator("forest-ruth")}, {}, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const StabilityCase& c = r.cases[0];
  expect_limit_below_gap(c, 1, kGapStartZeta01, kIslandLowZeta01, kIslandHighZeta01);
  EXPECT_NE(c.resolution.find("linear map"), std::string::npos) << c.resolution;
  // The linear limit is the gap's start, beside the measured one.
  ASSERT_TRUE(c.linear_dt);
  EXPECT_NEAR(*c.linear_dt, kGapStartZeta01, 1e-5);
  ASSERT_TRUE(c.theoretical_dt);
  EXPECT_EQ(*c.theoretical_dt, *c.linear_dt);
  EXPECT_EQ(c.theory_note.rfind("linear: ", 0), 0u) << c.theory_note;
  const Table t = r.table();
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "islands")]).empty(), false);
  EXPECT_EQ(std::get<Real>(t.rows[0][column(t, "linear_dt")]), *c.linear_dt);
}

TEST(StabilityIslands, ByRunsAloneTheGapIsFoundToo) {
  const auto r = run_stability({make_problem("spring-damped-under")}, {builtin_integrator("forest-ruth")}, runs_only(),
                               RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  expect_limit_below_gap(r.cases[0], 1, kGapStartZeta01, kIslandLowZeta01, kIslandHighZeta01);
  EXPECT_NE(r.cases[0].resolution.find("runs"), std::string::npos) << r.cases[0].resolution;
  EXPECT_FALSE(r.cases[0].linear_dt);
}

// Damping ratio 0.25 at w = 2: a gap only 2.6% wide (rho about 1.007 in it),
// which the 1% grid must not step over.
TEST(StabilityIslands, ANarrowGapAtAnotherDampingRatioIsNotSteppedOver) {
  const Problem p = quarter_damped_scene();
  const Real w = 2;
  for (const StabilitySettings& s : {StabilitySettings{}, runs_only()}) {
    const auto r = run_stability({p}, {builtin_integrator("forest-ruth")}, s, RunControl{1});
    ASSERT_EQ(r.cases.size(), 1u);
    expect_limit_below_gap(r.cases[0], w, kGapStartZeta025, kIslandLowZeta025, kIslandHighZeta025);
  }
  const auto linear = linear_stability_limit(p, builtin_integrator("forest-ruth"), 1e-3, 10);
  ASSERT_TRUE(linear);
  ASSERT_TRUE(linear->dt);
  EXPECT_NEAR(*linear->dt * w, kGapStartZeta025, 1e-5);
}

// Without damping the map's limits are the oscillator's formulas (the
// trace of forest-ruth's composed Verlet maps, 2, 2 sqrt(2)): two
// independent derivations of one number.
TEST(StabilityIslands, OnTheUndampedSpringTheLinearLimitIsTheFormula) {
  const Problem p = make_problem("spring");
  for (const char* name : {"symplectic-euler", "symplectic-euler-x", "velocity-verlet", "rk4", "forest-ruth"}) {
    SCOPED_TRACE(name);
    const auto linear = linear_stability_limit(p, builtin_integrator(name), 1e-3, 10);
    ASSERT_TRUE(linear);
    ASSERT_TRUE(linear->dt);
    EXPECT_NEAR(*linear->dt, *oscillator_stability_limit(name), 1e-5);
  }
}

// Explicit Euler multiplies the undamped oscillator's amplitude by
// sqrt(1 + h^2 w^2) a step: no h is stable. The value column says "none";
// the finite span's figure is a note.
TEST(StabilityIslands, ExplicitEulerOnTheUndampedSpringHasNoStableDt) {
  const auto r = run_stability({make_problem("spring")}, {builtin_integrator("explicit-euler")}, {}, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const StabilityCase& c = r.cases[0];
  EXPECT_FALSE(c.largest_stable_dt);
  EXPECT_TRUE(c.linear_unstable);
  ASSERT_TRUE(c.finite_span_dt);
  EXPECT_GT(*c.finite_span_dt, 0);
  EXPECT_EQ(c.theory_note.rfind("none: ", 0), 0u) << c.theory_note;
  const Table t = r.table();
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "largest_stable_dt")]), "none");
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "linear_dt")]), "none");
  // With damping the map has a limit: h w < 2 zeta (det = 1 - 2 zeta h w + h^2 w^2).
  const auto damped =
      linear_stability_limit(make_problem("spring-damped-under"), builtin_integrator("explicit-euler"), 1e-3, 10);
  ASSERT_TRUE(damped && damped->dt);
  EXPECT_NEAR(*damped->dt, 0.2, 1e-5);
}

// Power iteration (the map of large networks) against the dense spectral
// radius: in forest-ruth's gap one eigenvalue dominates (rho = 3.68998 at
// h w = 2, from the 2 x 2 map written out independently), and inside the
// stable interval (rho = 0.87536 at h w = 1) the estimate stays below 1.
TEST(StabilityIslands, PowerIterationFindsTheGapsGrowth) {
  auto map = LinearStepMap::make(make_problem("spring-damped-under"), builtin_integrator("forest-ruth"), 0.5);
  ASSERT_TRUE(map);
  ASSERT_TRUE(map->dense());
  const Real rho = map->spectral_radius(2);
  EXPECT_NEAR(rho, 3.68998, 1e-5);
  EXPECT_NEAR(map->growth_estimate(2), rho, 1e-3 * rho);
  EXPECT_NEAR(map->spectral_radius(1), 0.87536, 1e-5);
  EXPECT_LT(map->growth_estimate(1), 1);
  // The default cloth is past the dense limit: its check below the bisected
  // dt is by power iteration.
  const auto r = run_stability({make_problem("cloth")}, {builtin_integrator("symplectic-euler")}, {}, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_NE(r.cases[0].resolution.find("power iteration"), std::string::npos) << r.cases[0].resolution;
  EXPECT_TRUE(r.cases[0].largest_stable_dt);
}

// A free pair has rigid motions (translation, rotation): eigenvalue 1 in a
// Jordan block, whose computed eigenvalues scatter above 1 by ~1e-8. They
// must not make every h unstable: the pair's limit is its axial damped
// oscillator's, 2 (sqrt(1 + zeta^2) - zeta) for symplectic Euler (the trace
// condition of its 2 x 2 map), w = 1, zeta = 1/30.
TEST(StabilityIslands, RigidMotionsDoNotCountAsInstability) {
  const auto linear =
      linear_stability_limit(make_problem("spring-pair"), builtin_integrator("symplectic-euler"), 1e-3, 10);
  ASSERT_TRUE(linear);
  ASSERT_TRUE(linear->dt);
  const Real zeta = Real{1} / 30;
  EXPECT_NEAR(*linear->dt, 2 * (std::sqrt(1 + zeta * zeta) - zeta), 1e-4);
}

// Problems that are not spring networks have no map: orbits are checked by
// runs.
TEST(StabilityIslands, OrbitsHaveNoLinearMap) {
  EXPECT_FALSE(is_spring_problem(make_problem("kepler-circular")));
  EXPECT_TRUE(is_spring_problem(make_problem("cloth")));
  EXPECT_FALSE(LinearStepMap::make(make_problem("kepler-circular"), builtin_integrator("rk4"), 0.1));
}

}  // namespace
}  // namespace odeval

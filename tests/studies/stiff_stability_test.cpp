// The stability study on the stiff problems: theoretical limits from the
// computed w_max, implicit methods as A-stable, and the frame-time column.
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace odeval {

using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::column;
using output::Table;
using runs::kFrameTime;
using runs::run_stability;
using runs::StabilityCase;
using runs::StabilitySettings;
using runs::stable_at;
namespace {

// A stand-in for an implicit method (core's are written elsewhere): it
// leaves the state where it is, so it is stable at every dt, like an A-stable
// method on a damped problem. The study must know it by its name alone.
class Frozen final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-frozen", 1, 1, false}; }
  void step(const ParticleSystem& /*system*/, State& /*s*/, Real /*t*/, Real /*h*/) override {}
};

IntegratorChoice frozen() {
  return {"implicit-frozen", [] { return std::unique_ptr<Integrator>(std::make_unique<Frozen>()); }};
}

// What cloth-stiff must show: the explicit symplectic Euler diverges at
// the frame time and is stable at 0.9 of its computed limit 2 / w_max. Just
// above the limit it is unstable again: the computed w_max is the one that
// matters (the Gershgorin bound would put the limit 20% lower).
TEST(StiffStability, SymplecticEulerOnClothStiffObeysTheComputedLimit) {
  const Problem p = make_problem("cloth-stiff");
  const IntegratorChoice se = builtin_integrator("symplectic-euler");
  const Real limit = 2 / largest_frequency(p.system, p.initial, p.t0);
  const Real span = p.scales.time;  // one swing: thousands of steps at the limit
  EXPECT_FALSE(stable_at(p, se, kFrameTime, span, 10));
  EXPECT_TRUE(stable_at(p, se, 0.9 * limit, span, 10));
  EXPECT_FALSE(stable_at(p, se, 1.1 * limit, span, 10));
}

TEST(StiffStability, TheoreticalDtComesFromTheComputedFrequency) {
  const Problem p = make_problem("spring-stiff-chain");
  const Real w = largest_frequency(p.system, p.initial, p.t0);
  const auto r = run_stability({p}, {builtin_integrator("symplectic-euler"), builtin_integrator("rk4"), frozen()}, {},
                               RunControl{2});
  ASSERT_EQ(r.cases.size(), 3u);
  const Real limits[] = {2, 2 * std::sqrt(2.0)};
  for (std::size_t i = 0; i < 2; ++i) {
    const StabilityCase& c = r.cases[i];
    SCOPED_TRACE(c.integrator);
    ASSERT_TRUE(c.theoretical_dt);
    EXPECT_NEAR(*c.theoretical_dt, limits[i] / w, 1e-15 * limits[i] / w);
    EXPECT_EQ(c.theory_note.rfind("computed: ", 0), 0u) << c.theory_note;
    // The chain is linear (motion along its axis): the measured limit is the
    // theory's, less the few percent of the factor-10 bound (study_test.cpp).
    ASSERT_TRUE(c.largest_stable_dt);
    EXPECT_LE(*c.largest_stable_dt, *c.theoretical_dt * 1.001);
    EXPECT_GE(*c.largest_stable_dt, *c.theoretical_dt * 0.97);
    // h w_max at the frame time is 17: far outside.
    ASSERT_TRUE(c.stable_at_frame_time);
    EXPECT_FALSE(*c.stable_at_frame_time);
  }
  const StabilityCase& implicit = r.cases[2];
  EXPECT_FALSE(implicit.theoretical_dt);
  EXPECT_EQ(implicit.theory_note, "unconditionally stable (A-stable)");
  ASSERT_TRUE(implicit.stable_at_frame_time);
  EXPECT_TRUE(*implicit.stable_at_frame_time);
}

TEST(StiffStability, TheStudyRunsImplicitMethodsOnStiffProblemsAtTheFrameTimeOnly) {
  StabilitySettings s;
  s.bisect_implicit_on_stiff = false;
  const auto r = run_stability({make_problem("spring-stiff-chain"), make_problem("spring")},
                               {builtin_integrator("symplectic-euler"), frozen()}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 4u);
  EXPECT_TRUE(r.cases[0].largest_stable_dt);  // explicit: bisected as ever
  const StabilityCase& stiff = r.cases[1];
  EXPECT_FALSE(stiff.bisected);
  EXPECT_FALSE(stiff.largest_stable_dt);
  EXPECT_EQ(stiff.runs, 1);
  ASSERT_TRUE(stiff.stable_at_frame_time);
  EXPECT_TRUE(*stiff.stable_at_frame_time);
  EXPECT_EQ(stiff.theory_note, "unconditionally stable (A-stable)");
  EXPECT_TRUE(r.cases[3].bisected);  // not stiff: bisected
  const Table t = r.table();
  EXPECT_EQ(std::get<std::string>(t.rows[1][column(t, "largest_stable_dt")]), "not bisected");
}

TEST(StiffStability, TheFrameTimeColumnComesLastAndOnlyForStiffProblems) {
  const auto r = run_stability({make_problem("spring"), make_problem("spring-stiff-chain")},
                               {builtin_integrator("symplectic-euler")}, {}, RunControl{1});
  const Table t = r.table();
  // The report reads the first columns by name; new ones are appended
  // (precision, which names the case with problem and integrator, aside).
  const std::vector<std::string> expected = {
      "problem",        "integrator", "precision",   "span",        "largest_stable_dt",
      "theoretical_dt", "ratio",      "theory_note", "runs",        "stable_at_frame_time",
      "islands",        "linear_dt",  "resolution",  "verdict_code"};
  EXPECT_EQ(t.columns, expected);
  ASSERT_EQ(t.rows.size(), 2u);
  const std::size_t frame = column(t, "stable_at_frame_time");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[0][frame]));  // spring: not stiff
  EXPECT_EQ(std::get<bool>(t.rows[1][frame]), false);
  // The non-stiff spring keeps its stated w = 1 and no note.
  EXPECT_DOUBLE_EQ(std::get<Real>(t.rows[0][column(t, "theoretical_dt")]), 2.0);
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "theory_note")]), "");
}

}  // namespace
}  // namespace odeval

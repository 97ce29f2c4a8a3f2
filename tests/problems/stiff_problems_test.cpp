// The stiff problems: cloth-stiff needs explicit steps below a
// hundredth of the frame time, spring-stiff-chain spans six decades of
// stiffness, and their ladders reach what they claim.
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace odeval {
namespace {

constexpr Real kFrame = Real{1} / 60;

// The springs as an edge list, from either spring force (the cloths hold a
// GridSprings).
std::vector<Spring> springs_of(const Problem& p) {
  for (const auto& f : p.system.forces()) {
    if (const auto* s = dynamic_cast<const SpringNetwork*>(f.get())) return s->springs();
    if (const auto* g = dynamic_cast<const GridSprings*>(f.get())) return g->edges();
  }
  throw std::logic_error("no springs");
}

TEST(ClothStiff, ExplicitStepsMustBeAHundredthOfTheFrameTime) {
  const Problem p = make_problem("cloth-stiff");
  const Real w = largest_frequency(p.system, p.initial, p.t0);
  // Symplectic Euler's limit 2 / w_max at most the frame time / 100.
  EXPECT_GE(w * kFrame / 2, 100);
  ASSERT_TRUE(p.max_frequency);
  EXPECT_DOUBLE_EQ(*p.max_frequency, w);  // computed, not the bound
  EXPECT_EQ(p.stiffness, Stiffness::stiff);
  EXPECT_FALSE(p.conserves_energy);  // damped, like the cloth
  EXPECT_TRUE(p.system.velocity_dependent());
}

TEST(ClothStiff, IsTheClothWithStifferSpringsAtAFixedSize) {
  const Problem stiff = make_problem("cloth-stiff", {.cloth_size = 4});  // the size option is ignored
  const Problem cloth = make_problem("cloth", {.cloth_size = 12});
  ASSERT_EQ(stiff.system.size(), 144);
  EXPECT_EQ(stiff.system.pinned_count(), 2);
  EXPECT_EQ(stiff.initial, cloth.initial);
  EXPECT_EQ(stiff.system.masses(), cloth.system.masses());
  const auto& s = springs_of(stiff);
  const auto& c = springs_of(cloth);
  ASSERT_EQ(s.size(), c.size());
  ASSERT_EQ(s.size(), 506u);  // 2 x 11 x 12 structural + 2 x 121 shear
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].i, c[i].i);
    EXPECT_EQ(s[i].j, c[i].j);
    EXPECT_EQ(s[i].rest_length, c[i].rest_length);
    EXPECT_EQ(s[i].stiffness, 2000 * c[i].stiffness);
  }
  EXPECT_EQ(stiff.scales.time, cloth.scales.time);
  EXPECT_EQ(stiff.scales.length, cloth.scales.length);
}

TEST(ClothStiff, LadderStartsAtTheFrameTimeAndEndsInsideTheExplicitStableRange) {
  const Problem p = make_problem("cloth-stiff");
  const Real w = *p.max_frequency;
  EXPECT_EQ(p.run.dt_max, kFrame);
  EXPECT_EQ(p.run.output_interval, kFrame);
  EXPECT_EQ(p.run.drift_dt, kFrame);
  // The coarse levels beyond every explicit limit (rk4's 2.83 the widest)...
  EXPECT_GT(p.run.dt_max * w, 2 * std::sqrt(2.0));
  // ...and at least 3 finest levels inside forest-ruth's 1.5735 (the narrowest).
  int stable_levels = 0;
  for (int k = 0; k < p.run.levels; ++k) stable_levels += std::ldexp(p.run.dt_max, -k) * w <= 1.5;
  EXPECT_GE(stable_levels, 3);
  EXPECT_LE(stable_levels, 5);  // and not many more: the finest levels cost most
  // A few swing periods of drift, at the frame time.
  EXPECT_GE(p.run.drift_t_end, 2 * p.scales.time);
  EXPECT_LE(p.run.drift_t_end, 5 * p.scales.time);
}

TEST(SpringStiffChain, SpringsSpanSixDecadesOfStiffness) {
  const Problem p = make_problem("spring-stiff-chain");
  const auto& springs = springs_of(p);
  ASSERT_EQ(springs.size(), 7u);
  const auto [lo, hi] = std::minmax_element(springs.begin(), springs.end(),
                                            [](const Spring& a, const Spring& b) { return a.stiffness < b.stiffness; });
  EXPECT_EQ(lo->stiffness, 1);
  EXPECT_EQ(hi->stiffness, 1e6);
  EXPECT_DOUBLE_EQ(std::log10(hi->stiffness / lo->stiffness), 6);
  // A chain: spring i joins particles i and i + 1, pinned at one end only.
  for (std::size_t i = 0; i < springs.size(); ++i) {
    EXPECT_EQ(springs[i].i, static_cast<Index>(i));
    EXPECT_EQ(springs[i].j, static_cast<Index>(i + 1));
    EXPECT_EQ(springs[i].damping, 0);
  }
  EXPECT_EQ(p.system.pinned_count(), 1);
  EXPECT_TRUE(p.system.pinned(0));
  EXPECT_TRUE(p.conserves_energy);
  EXPECT_EQ(p.stiffness, Stiffness::stiff);
}

TEST(SpringStiffChain, EverySpringHoldsTheSameEnergyAndTheMotionIsOnALine) {
  const Problem p = make_problem("spring-stiff-chain");
  // k s^2 / 2 = 0.1^2 / 2 per spring, 7 springs, released at rest.
  // (r - l) of the stiffest spring, 1e-4 at r ~ 1, carries roundoff ~1e-16.
  EXPECT_NEAR(p.system.energy(p.initial), 7 * 0.005, 1e-13);
  EXPECT_EQ(p.scales.energy, p.system.energy(p.initial));
  EXPECT_TRUE(p.initial.v().isZero(0));
  EXPECT_TRUE(p.initial.x().bottomRows(2).isZero(0));
}

TEST(SpringStiffChain, FrequenciesSpanThreeDecadesAndTheLadderReachesTheAsymptoticRange) {
  const Problem p = make_problem("spring-stiff-chain");
  const Real w = largest_frequency(p.system, p.initial, p.t0);
  EXPECT_DOUBLE_EQ(*p.max_frequency, w);
  // The axial modes (the excited ones) are those of the 1-D chain, K
  // tridiagonal from the springs, unit masses: from ~0.95 rad/s (the free
  // end) to ~1054 (next to the anchor). The other 14 are transverse, with
  // the stretched springs' stiffness k (1 - l / r).
  const auto& springs = springs_of(p);
  Eigen::MatrixXd k_axial = Eigen::MatrixXd::Zero(7, 7);
  for (const Spring& s : springs) {
    const Index a = s.i - 1, b = s.j - 1;  // free particles 1..7 as 0..6; -1 is the anchor
    k_axial(b, b) += s.stiffness;
    if (a >= 0) {
      k_axial(a, a) += s.stiffness;
      k_axial(a, b) -= s.stiffness;
      k_axial(b, a) -= s.stiffness;
    }
  }
  const VectorX axial = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k_axial).eigenvalues().cwiseSqrt();
  const VectorX all = linearised_frequencies(p.system, p.initial);
  ASSERT_EQ(all.size(), 21);
  for (Index i = 0; i < 7; ++i) {
    EXPECT_LE((all.array() - axial[i]).abs().minCoeff(), 1e-9 * axial[i]) << axial[i];
  }
  EXPECT_GT(axial[0], 0.9);
  EXPECT_LT(axial[0], 1.0);
  EXPECT_NEAR(w, axial[6], 1e-9 * w);
  EXPECT_GT(w, 1000);
  EXPECT_LT(w, 1100);
  EXPECT_NEAR(p.scales.time, 2 * std::acos(-1.0), 1e-15);  // the slow end's period, 2 pi sqrt(m / k_min)
  // The ladder from h w_max <= 0.3 down to the asymptotic range of the
  // first-order methods: h w_max small, and h w_max^2 t_end small (explicit
  // and backward Euler's amplitude error) at the 4 finest levels, in a few
  // hundred thousand steps a method.
  const Real coarse = p.run.dt_max * w, fine = std::ldexp(p.run.dt_max, -(p.run.levels - 1)) * w;
  EXPECT_LE(coarse, 0.3);
  EXPECT_GE(coarse, 0.15);
  EXPECT_LE(fine, 1e-3);
  EXPECT_LE(std::ldexp(p.run.dt_max, -(p.run.levels - 4)) * w * w * p.run.t_end, 0.5);
  Real steps = 0;
  for (int k = 0; k < p.run.levels; ++k) steps += p.run.t_end / std::ldexp(p.run.dt_max, -k);
  EXPECT_LE(steps, 1e6);
}

// Backward Euler at the frame time, h w_max = 250: its Newton iteration
// converges at every step of the swing. Damping the updates by the size of
// the residual stalled it at t = 1/6 s (the residual, dominated by the
// stiffest springs, grew along updates that brought every velocity closer);
// the natural monotonicity test does not.
TEST(ClothStiff, BackwardEulerConvergesAtEveryStepAtTheFrameTime) {
  const Problem p = make_problem("cloth-stiff");
  ImplicitEuler be;
  State s = p.initial;
  const IntegrationOutcome out =
      integrate(p.system, be, s, p.t0, kFrame, 30, [](std::int64_t, Real, const State&) { return true; });
  EXPECT_FALSE(out.diverged) << out.failure;
  EXPECT_EQ(out.steps, 30);
  // A cloth released under gravity falls: it loses potential energy.
  EXPECT_LT(p.system.energy(s, out.time), p.system.energy(p.initial, p.t0));
}

}  // namespace
}  // namespace odeval

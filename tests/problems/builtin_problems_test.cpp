// Hand-derived initial invariants and parameters of the built-in problems.
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>
#include <vector>

namespace odeval {
namespace {

constexpr Real kTight = 1e-14;

// The springs as an edge list, from either spring force (the cloths hold a
// GridSprings).
std::vector<Spring> springs_of(const Problem& p) {
  for (const auto& f : p.system.forces()) {
    if (const auto* s = dynamic_cast<const SpringNetwork*>(f.get())) return s->springs();
    if (const auto* g = dynamic_cast<const GridSprings*>(f.get())) return g->edges();
  }
  throw std::logic_error("no springs");
}

TEST(SpringProblem, StartsWithEnergyHalfKAmplitudeSquared) {
  const Problem p = make_problem("spring");
  // xi0 = 0.3, v0 = 0.4, k = m = 1: E = (0.4^2 + 0.3^2) / 2 = 0.125 = k A^2 / 2 with A = 0.5.
  EXPECT_NEAR(p.system.energy(p.initial), 0.125, kTight);
  EXPECT_DOUBLE_EQ(p.scales.length, 0.5);
  EXPECT_DOUBLE_EQ(p.scales.energy, 0.25);  // k L^2, not |E0|
  EXPECT_DOUBLE_EQ(p.scales.time, 2 * std::numbers::pi);
  EXPECT_EQ(p.max_frequency, 1.0);
  EXPECT_TRUE(p.conserves_energy);
  EXPECT_FALSE(p.conserves_momentum);  // the anchor pushes back
  EXPECT_TRUE(p.system.pinned(0));
  EXPECT_FALSE(p.system.pinned(1));
}

TEST(SpringProblem, ExactSolutionIsTheHarmonicOscillator) {
  const Problem p = make_problem("spring");
  const Real t = 1.3;
  const State s = p.exact(t);
  EXPECT_NEAR(s.x()(0, 1), 10 + 0.3 * std::cos(t) + 0.4 * std::sin(t), kTight);
  EXPECT_NEAR(s.v()(0, 1), -0.3 * std::sin(t) + 0.4 * std::cos(t), kTight);
  EXPECT_EQ(s.x().col(0), p.initial.x().col(0));  // the anchor stays
}

TEST(DampedSprings, DampingIsTwiceTheRatioForUnitMassAndStiffness) {
  const auto damping = [](const char* name) { return springs_of(make_problem(name)).front().damping; };
  EXPECT_DOUBLE_EQ(damping("spring"), 0.0);
  EXPECT_DOUBLE_EQ(damping("spring-damped-under"), 0.2);
  EXPECT_DOUBLE_EQ(damping("spring-damped-critical"), 2.0);
  EXPECT_DOUBLE_EQ(damping("spring-damped-over"), 4.0);
  for (const char* name : {"spring-damped-under", "spring-damped-critical", "spring-damped-over"}) {
    const Problem p = make_problem(name);
    EXPECT_FALSE(p.conserves_energy) << name;
    EXPECT_NEAR(p.system.energy(p.initial), 0.125, kTight) << name;
    const auto& form = std::get<OscillatorMapping>(*p.closed_form);
    EXPECT_EQ(form.oscillator.c, damping(name)) << name;
  }
}

TEST(SpringPair, ConservesMomentumAndStartsWithTheSumOfMV) {
  const Problem p = make_problem("spring-pair");
  EXPECT_TRUE(p.conserves_momentum);
  EXPECT_TRUE(p.conserves_angular_momentum);
  EXPECT_FALSE(p.conserves_energy);
  EXPECT_EQ(p.system.pinned_count(), 0);
  // 1 (0.1, 0.5, 0.2) + 3 (0.3, -0.2, 0.4).
  EXPECT_LE((p.system.momentum(p.initial) - Vec3(1.0, -0.1, 1.4)).norm(), kTight);
  // Not planar: the angular momentum has components off every axis.
  EXPECT_GT(p.initial.x().row(2).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(p.max_frequency, 1.0);  // sqrt(k / mu) = sqrt(0.75 / 0.75)
}

TEST(Rope, IsAStraightHorizontalChainPinnedAtOneEnd) {
  const Problem p = make_problem("rope");
  ASSERT_EQ(p.system.size(), 20);
  EXPECT_EQ(p.system.pinned_count(), 1);
  EXPECT_TRUE(p.system.pinned(0));
  EXPECT_TRUE(p.initial.x().row(1).isZero(0));  // horizontal line y = 0
  EXPECT_TRUE(p.initial.v().isZero(0));         // released at rest
  const auto& springs = springs_of(p);
  ASSERT_EQ(springs.size(), 19u);
  for (const Spring& s : springs) {
    EXPECT_EQ(s.j, s.i + 1);
    EXPECT_NEAR(s.rest_length, 0.05, kTight);
    EXPECT_GT(s.damping, 0);
  }
  // At rest on y = 0 every potential is zero.
  EXPECT_NEAR(p.system.energy(p.initial), 0, kTight);
  // Gershgorin on a uniform chain: 4 k / m, so w <= 2 sqrt(k / m) = 2 sqrt(400 / 0.01) = 400.
  ASSERT_TRUE(p.max_frequency);
  EXPECT_NEAR(*p.max_frequency, 400, 1e-9);
  EXPECT_FALSE(p.conserves_momentum);
}

TEST(Cloth, HasStructuralAndShearSpringsAndTwoPinnedCorners) {
  const Problem p = make_problem("cloth");
  ASSERT_EQ(p.system.size(), 256);
  EXPECT_EQ(p.system.pinned_count(), 2);
  EXPECT_TRUE(p.system.pinned(0));
  EXPECT_TRUE(p.system.pinned(15));
  // Structural 2 n (n - 1) = 480, shear 2 (n - 1)^2 = 450.
  EXPECT_EQ(springs_of(p).size(), 930u);
  for (const Spring& s : springs_of(p)) {
    EXPECT_EQ(s.rest_length, (p.initial.x().col(s.j) - p.initial.x().col(s.i)).norm());
  }
  // Bending springs (i, i + 2) along both directions: 2 n (n - 2) = 448 more.
  EXPECT_EQ(springs_of(make_problem("cloth", {.cloth_bending = true})).size(), 930u + 448u);
  EXPECT_EQ(springs_of(make_problem("cloth", {.cloth_size = 3})).size(), 12u + 8u);
  EXPECT_NEAR(p.system.masses().sum(), 0.5, kTight);
}

// A cloth is a grid: it gets the stencil kernel without being asked, and its
// edges are, spring for spring and in order, the edge list it used to build
// (structural (i, i+1), (i, i+n); shear (i, i+n+1), (i+1, i+n); bending
// (i, i+2), (i, i+2n); cell by cell).
TEST(Cloth, IsAGridSpringForceWithTheEdgeListsSprings) {
  for (const bool bending : {false, true}) {
    SCOPED_TRACE(bending);
    constexpr int n = 5;
    const Problem p = make_problem("cloth", {.cloth_size = n, .cloth_bending = bending});
    const auto* grid = dynamic_cast<const GridSprings*>(p.system.forces().front().get());
    ASSERT_NE(grid, nullptr);
    EXPECT_TRUE(grid->stencil());
    std::vector<Spring> expected;
    const auto at = [](int i, int j) { return static_cast<Index>(j) * n + i; };
    const auto link = [&](Index a, Index b, Real k) {
      expected.push_back({a, b, k, (p.initial.x().col(b) - p.initial.x().col(a)).norm(), 0.02});
    };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        if (i + 1 < n) link(at(i, j), at(i + 1, j), 50);
        if (j + 1 < n) link(at(i, j), at(i, j + 1), 50);
        if (i + 1 < n && j + 1 < n) {
          link(at(i, j), at(i + 1, j + 1), 50);
          link(at(i + 1, j), at(i, j + 1), 50);
        }
        if (bending && i + 2 < n) link(at(i, j), at(i + 2, j), 10);
        if (bending && j + 2 < n) link(at(i, j), at(i, j + 2), 10);
      }
    }
    const std::vector<Spring> got = springs_of(p);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(got[k].i, expected[k].i);
      EXPECT_EQ(got[k].j, expected[k].j);
      EXPECT_EQ(got[k].stiffness, expected[k].stiffness);
      EXPECT_EQ(got[k].rest_length, expected[k].rest_length);  // bit for bit
      EXPECT_EQ(got[k].damping, expected[k].damping);
    }
  }
  // A 2 x 2 cloth has no room for bending springs.
  EXPECT_EQ(springs_of(make_problem("cloth", {.cloth_size = 2, .cloth_bending = true})).size(), 6u);
}

TEST(FreeFall, StartsWithEnergyMGH) {
  const Problem p = make_problem("free-fall");
  EXPECT_NEAR(p.system.energy(p.initial), 1 * 9.81 * 10, 1e-12);
  EXPECT_DOUBLE_EQ(p.scales.energy, 98.1);
  EXPECT_TRUE(p.conserves_energy);
  EXPECT_FALSE(p.conserves_momentum);
  const State s = p.exact(1);
  EXPECT_NEAR(s.x()(1, 0), 10 - 9.81 / 2, 1e-12);
  EXPECT_NEAR(s.v()(1, 0), -9.81, 1e-12);
}

TEST(ProjectileDrag, StartsWithKineticEnergyOnly) {
  const Problem p = make_problem("projectile-drag");
  EXPECT_NEAR(p.system.energy(p.initial), 0.5 * (100 + 100), 1e-12);
  EXPECT_FALSE(p.conserves_energy);
  EXPECT_FALSE(p.conserves_momentum);
  EXPECT_FALSE(p.conserves_angular_momentum);
}

// Two bodies of mass 1/2, G = 1: reduced mass 1/4, relative specific energy
// -1/2, so E = (1/4)(-1/2) = -1/8; L = (1/4) q x v.
TEST(Kepler, CircularOrbitInvariants) {
  const Problem p = make_problem("kepler-circular");
  EXPECT_NEAR(p.system.energy(p.initial), -0.125, kTight);
  EXPECT_DOUBLE_EQ(p.scales.energy, 0.125);
  EXPECT_LE(p.system.momentum(p.initial).norm(), kTight);
  EXPECT_LE((p.system.angular_momentum(p.initial) - Vec3(0, 0, 0.25)).norm(), kTight);
  // Half a period later the two bodies have swapped places.
  const State half = p.exact(std::numbers::pi);
  EXPECT_LE((half.x().col(0) - Vec3(0.5, 0, 0)).norm(), 1e-13);
  EXPECT_LE((half.x().col(1) - Vec3(-0.5, 0, 0)).norm(), 1e-13);
}

TEST(Kepler, EccentricOrbitInvariants) {
  const Problem p = make_problem("kepler-eccentric");
  // q = (0.4, 0), w = (0, 2): KE = (1/2)(1/4) 4 = 1/2, U = -(1/4) / 0.4 = -5/8.
  EXPECT_NEAR(p.system.energy(p.initial), -0.125, kTight);
  EXPECT_LE((p.system.angular_momentum(p.initial) - Vec3(0, 0, 0.2)).norm(), kTight);
  EXPECT_LE((p.initial.x().col(1) - p.initial.x().col(0) - Vec3(0.4, 0, 0)).norm(), 0);
  // One period later: back at pericentre.
  const State s = p.exact(2 * std::numbers::pi);
  EXPECT_LE((s.x() - p.initial.x()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((s.v() - p.initial.v()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FigureEight, HasZeroMomentumAndTheClosedFormEnergy) {
  const Problem p = make_problem("figure-eight");
  EXPECT_TRUE(p.system.momentum(p.initial).isZero(0));  // v1 + v2 + v3 = -v3/2 - v3/2 + v3 exactly
  EXPECT_TRUE(p.initial.x().rowwise().sum().isZero(0));
  // KE = (1/2)(|v3|^2 + 2 |v3|^2 / 4); r12 = 2 |x1|, r13 = r23 = |x1|.
  const Real v3 = std::hypot(-0.93240737144104, -0.86473146092102);
  const Real x1 = std::hypot(0.97000435669734, -0.24308753153583);
  const Real energy = 0.75 * v3 * v3 - 1 / (2 * x1) - 2 / x1;
  EXPECT_NEAR(p.system.energy(p.initial), energy, kTight);
  EXPECT_DOUBLE_EQ(p.scales.energy, std::abs(energy));
  EXPECT_DOUBLE_EQ(p.scales.time, 6.32591398292621);
  EXPECT_FALSE(p.exact);
}

TEST(OuterSolarSystem, SixBodiesHeliocentric) {
  const Problem p = make_problem("outer-solar-system");
  ASSERT_EQ(p.system.size(), 6);
  EXPECT_TRUE(p.initial.x().col(0).isZero(0));
  EXPECT_TRUE(p.initial.v().col(0).isZero(0));
  EXPECT_LT(p.system.energy(p.initial), 0);
  EXPECT_DOUBLE_EQ(p.scales.energy, std::abs(p.system.energy(p.initial)));
  // Jupiter's period, about 4333 days (11.86 years).
  EXPECT_NEAR(p.scales.time, 4333, 60);
}

}  // namespace
}  // namespace odeval

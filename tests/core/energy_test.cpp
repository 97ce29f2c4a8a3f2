// Energy, momentum and angular momentum, and the energy budget of damping.
#include "support/systems.hpp"

#include <odeval/core/integrators/rk4.hpp>

#include <gtest/gtest.h>

namespace odeval {
namespace {

TEST(Invariants, HandComputedTwoParticleCase) {
  VectorX m(2);
  m << 2, 3;
  ParticleSystem sys(m);
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 4.0, 1.0, 0}}, 2));
  sys.add(std::make_shared<UniformGravity>());
  State s(2);
  s.x().col(0) = Vec3(0, 1, 0);
  s.x().col(1) = Vec3(2, 1, 0);
  s.v().col(0) = Vec3(1, 0, 0);
  s.v().col(1) = Vec3(0, 0, 2);
  // Kinetic 1/2 * 2 * 1 + 1/2 * 3 * 4 = 7; spring 1/2 * 4 * (2 - 1)^2 = 2;
  // gravity potential (2 + 3) * 9.81 * 1.
  EXPECT_DOUBLE_EQ(sys.kinetic_energy(s), 7.0);
  EXPECT_NEAR(sys.potential_energy(s), 2.0 + 5 * 9.81, 1e-12);
  EXPECT_NEAR(sys.energy(s), 9.0 + 5 * 9.81, 1e-12);
  EXPECT_EQ(sys.momentum(s), Vec3(2, 0, 6));
  // L = 2 (0,1,0) x (1,0,0) + 3 (2,1,0) x (0,0,2) = 2 (0,0,-1) + 3 (2,-4,0).
  EXPECT_EQ(sys.angular_momentum(s), Vec3(6, -12, -2));
}

TEST(Invariants, PinnedParticlesHaveNoInertiaInTheStep) {
  VectorX m(2);
  m << 1, 1;
  ParticleSystem sys(m, {true, false});
  EXPECT_TRUE(sys.pinned(0));
  EXPECT_FALSE(sys.pinned(1));
  EXPECT_EQ(sys.inverse_masses()[0], 0.0);
  EXPECT_EQ(sys.pinned_count(), 1);
}

TEST(Invariants, RejectsBadMassesNamingTheParticle) {
  VectorX m(3);
  m << 1, 0, 1;
  try {
    ParticleSystem sys(m);
    FAIL() << "accepted a zero mass";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "mass of particle 1: expected a finite value > 0, got 0");
  }
  EXPECT_THROW(ParticleSystem(VectorX::Ones(2), {true}), std::invalid_argument);
}

// A chain of 5 masses on damped springs, pinned at one end, under gravity,
// integrated with a fine rk4 step: the energy decreases at every step, and
// energy plus the dissipated work (trapezoidal quadrature of the power) is
// constant to far below the energy scale.
TEST(Invariants, DampedChainLosesEnergyMonotonicallyAndKeepsItsBudget) {
  const Index n = 5;
  ParticleSystem sys(VectorX::Constant(n, 0.2), {true, false, false, false, false});
  std::vector<Spring> springs;
  for (Index i = 0; i + 1 < n; ++i) springs.push_back({i, i + 1, 50.0, 0.25, 0.4});
  sys.add(std::make_shared<SpringNetwork>(springs, n));
  sys.add(std::make_shared<UniformGravity>());
  State s(n);
  for (Index i = 0; i < n; ++i) s.x().col(i) = Vec3(0.25 * static_cast<Real>(i), 0, 0);

  RungeKutta4 rk4;
  const Real h = 1e-4;
  const Real e0 = sys.energy(s);
  const Real energy_scale = 50.0 * 0.25 * 0.25;  // k l^2
  Real work = 0;
  Real power = sys.dissipated_power(s);
  Real previous = e0;
  int increases = 0;
  Real worst_budget = 0;
  for (int k = 0; k < 20000; ++k) {
    rk4.step(sys, s, k * h, h);
    const Real e = sys.energy(s);
    const Real p = sys.dissipated_power(s);
    work += h * (power + p) / 2;
    power = p;
    // Monotone up to roundoff in E (~1e-16 E_s): starting from rest the
    // dissipation of the first steps is O(h^3), below what E can resolve.
    if (e > previous + 1e-14 * energy_scale) ++increases;
    previous = e;
    worst_budget = std::max(worst_budget, std::abs(e + work - e0) / energy_scale);
  }
  EXPECT_EQ(increases, 0);
  EXPECT_LT(sys.energy(s), e0 - 0.1 * energy_scale);  // it really dissipated
  // Trapezoidal rule error is O(h^2) ~ 1e-8 relative here; 1e-6 leaves a margin.
  EXPECT_LT(worst_budget, 1e-6);
}

}  // namespace
}  // namespace odeval

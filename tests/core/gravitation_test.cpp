// Newtonian gravitation and uniform gravity on cases computed by hand.
#include "support/systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace odeval {
namespace {

TEST(Gravitation, TwoBodiesAttractWithGm1m2OverDSquaredAlongTheirLine) {
  // m1 = 3, m2 = 5, G = 2, separation d = (3, 4, 0), |d| = 5:
  // |f| = 2 * 3 * 5 / 25 = 1.2, direction (0.6, 0.8, 0).
  VectorX m(2);
  m << 3, 5;
  State s(2);
  s.x().col(0) = Vec3(1, 1, 1);
  s.x().col(1) = Vec3(4, 5, 1);
  Matrix3X f = Matrix3X::Zero(3, 2);
  Gravitation(2.0).accumulate({0, s.x(), s.v(), m}, f);
  EXPECT_NEAR(f(0, 0), 1.2 * 0.6, 1e-15);
  EXPECT_NEAR(f(1, 0), 1.2 * 0.8, 1e-15);
  EXPECT_EQ(f(2, 0), 0.0);
  EXPECT_NEAR(f(0, 1), -1.2 * 0.6, 1e-15);
  EXPECT_NEAR(f(1, 1), -1.2 * 0.8, 1e-15);
  // U = -G m1 m2 / d = -6.
  EXPECT_NEAR(Gravitation(2.0).potential_energy({0, s.x(), s.v(), m}), -6.0, 1e-15);
}

TEST(Gravitation, SofteningReplacesDSquaredByDSquaredPlusEpsSquared) {
  // d = 3 along x, eps = 4: |f| = G m1 m2 d / (d^2 + eps^2)^{3/2} = 3 / 125.
  VectorX m = VectorX::Ones(2);
  State s(2);
  s.x().col(1) = Vec3(3, 0, 0);
  Matrix3X f = Matrix3X::Zero(3, 2);
  Gravitation(1.0, 4.0).accumulate({0, s.x(), s.v(), m}, f);
  EXPECT_NEAR(f(0, 0), 3.0 / 125, 1e-16);
  EXPECT_NEAR(Gravitation(1.0, 4.0).potential_energy({0, s.x(), s.v(), m}), -1.0 / 5, 1e-16);
}

TEST(Gravitation, DefaultConstantIsSI) { EXPECT_DOUBLE_EQ(Gravitation().G(), 6.67e-11); }

TEST(Gravitation, RejectsNonPositiveGAndNegativeSoftening) {
  EXPECT_THROW(Gravitation(0.0), std::invalid_argument);
  EXPECT_THROW(Gravitation(-1.0), std::invalid_argument);
  EXPECT_THROW(Gravitation(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(Gravitation(NAN), std::invalid_argument);
}

TEST(UniformGravity, ForceIsMassTimesGAndPotentialIsMinusMgx) {
  VectorX m(2);
  m << 2, 3;
  State s(2);
  s.x().col(0) = Vec3(0, 10, 0);
  s.x().col(1) = Vec3(1, -2, 5);
  Matrix3X f = Matrix3X::Zero(3, 2);
  const UniformGravity g;
  g.accumulate({0, s.x(), s.v(), m}, f);
  EXPECT_DOUBLE_EQ(f(1, 0), -2 * 9.81);
  EXPECT_DOUBLE_EQ(f(1, 1), -3 * 9.81);
  EXPECT_EQ(f(0, 0), 0.0);
  // U = m g h: 2 * 9.81 * 10 + 3 * 9.81 * (-2).
  EXPECT_NEAR(g.potential_energy({0, s.x(), s.v(), m}), 9.81 * (20 - 6), 1e-12);
}

TEST(LinearDrag, OpposesVelocityAndDissipatesCTimesVSquared) {
  VectorX m = VectorX::Ones(1);
  State s(1);
  s.v().col(0) = Vec3(1, -2, 2);
  Matrix3X f = Matrix3X::Zero(3, 1);
  const LinearDrag drag(0.5);
  drag.accumulate({0, s.x(), s.v(), m}, f);
  EXPECT_DOUBLE_EQ(f(0, 0), -0.5);
  EXPECT_DOUBLE_EQ(f(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(drag.dissipated_power({0, s.x(), s.v(), m}), 0.5 * 9);
  EXPECT_THROW(LinearDrag(-1), std::invalid_argument);
}

}  // namespace
}  // namespace odeval

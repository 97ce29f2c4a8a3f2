// The damped spring force: signs and magnitudes on cases computed by hand.
#include "support/systems.hpp"

#include <gtest/gtest.h>

#include <random>

namespace odeval {
namespace {

Matrix3X spring_force(const State& s, const Spring& spring) {
  const VectorX m = VectorX::Ones(s.size());
  SpringNetwork net({spring}, s.size());
  Matrix3X f = Matrix3X::Zero(3, s.size());
  net.accumulate({0, s.x(), s.v(), m}, f);
  return f;
}

State pair(const Vec3& xi, const Vec3& xj, const Vec3& vi = Vec3::Zero(), const Vec3& vj = Vec3::Zero()) {
  State s(2);
  s.x().col(0) = xi;
  s.x().col(1) = xj;
  s.v().col(0) = vi;
  s.v().col(1) = vj;
  return s;
}

TEST(Spring, StretchedSpringPullsTheEndsTogether) {
  // Length 3, rest 1, k = 2: |f| = 2 * (3 - 1) = 4, i pulled toward j (+x).
  const Matrix3X f = spring_force(pair({0, 0, 0}, {3, 0, 0}), {0, 1, 2.0, 1.0, 0});
  EXPECT_DOUBLE_EQ(f(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(f(0, 1), -4.0);
  EXPECT_EQ(f(1, 0), 0.0);
  EXPECT_EQ(f(2, 0), 0.0);
}

TEST(Spring, CompressedSpringPushesTheEndsApart) {
  // Along y: length 0.5, rest 2, k = 4: |f| = 4 * 1.5 = 6, i pushed away from j (-y).
  const Matrix3X f = spring_force(pair({0, 1, 0}, {0, 1.5, 0}), {0, 1, 4.0, 2.0, 0});
  EXPECT_DOUBLE_EQ(f(1, 0), -6.0);
  EXPECT_DOUBLE_EQ(f(1, 1), 6.0);
}

TEST(Spring, ForceActsAlongTheSpringInThreeDimensions) {
  // d = (2, 3, 6), |d| = 7, rest 4, k = 1: f_i = 3 * d / 7.
  const Matrix3X f = spring_force(pair({1, 1, 1}, {3, 4, 7}), {0, 1, 1.0, 4.0, 0});
  EXPECT_NEAR(f(0, 0), 6.0 / 7, 1e-15);
  EXPECT_NEAR(f(1, 0), 9.0 / 7, 1e-15);
  EXPECT_NEAR(f(2, 0), 18.0 / 7, 1e-15);
}

TEST(Spring, DampingOpposesTheRateOfElongation) {
  // At rest length (no elastic force), j moving away from i at 2 m/s, nu = 3:
  // the damping force pulls i toward j with 3 * 2 = 6 and j back with 6.
  const Matrix3X stretching = spring_force(pair({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {2, 0, 0}), {0, 1, 5.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(stretching(0, 0), 6.0);
  EXPECT_DOUBLE_EQ(stretching(0, 1), -6.0);
  // Closing at 2 m/s: the force pushes the ends apart.
  const Matrix3X closing = spring_force(pair({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {-2, 0, 0}), {0, 1, 5.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(closing(0, 0), -6.0);
  EXPECT_DOUBLE_EQ(closing(0, 1), 6.0);
}

TEST(Spring, DampingIgnoresMotionAcrossTheSpring) {
  // j moves perpendicular to the spring: no elongation rate, no damping force.
  const Matrix3X f = spring_force(pair({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 5, 0}), {0, 1, 5.0, 1.0, 3.0});
  EXPECT_EQ(f.norm(), 0.0);
}

TEST(Spring, PotentialAndDissipatedPower) {
  // Length 3, rest 1, k = 2: U = 1/2 * 2 * 4 = 4. Elongation rate 2, nu = 3: P = 12.
  const State s = pair({0, 0, 0}, {3, 0, 0}, {0, 0, 0}, {2, 0, 0});
  const VectorX m = VectorX::Ones(2);
  const SpringNetwork net({{0, 1, 2.0, 1.0, 3.0}}, 2);
  const ForceInput in{0, s.x(), s.v(), m};
  EXPECT_DOUBLE_EQ(net.potential_energy(in), 4.0);
  EXPECT_DOUBLE_EQ(net.dissipated_power(in), 12.0);
  EXPECT_TRUE(net.velocity_dependent());
  EXPECT_FALSE(SpringNetwork({{0, 1, 2.0, 1.0, 0.0}}, 2).velocity_dependent());
}

// The contiguous 3 x N layout takes a loop on plain pointers; any other
// stride, the per-spring formula through Eigen views. Both add the same bits
// to what f holds, damped or not.
TEST(Spring, ContiguousAndStridedLayoutsAddTheSameBits) {
  std::mt19937_64 rng(11);
  const Index n = 20;
  const State s = testing::random_state(rng, n);
  const VectorX m = testing::random_masses(rng, n);
  for (const Real damping : {0.0, 0.5}) {
    const SpringNetwork net(testing::random_springs(rng, n, 60, damping), n);
    ASSERT_EQ(net.velocity_dependent(), damping != 0);
    Matrix3X before(3, n);
    for (Index i = 0; i < n; ++i) before.col(i) = testing::random_vec(rng);
    Matrix3X contiguous = before;
    net.accumulate({0, s.x(), s.v(), m}, contiguous);
    Eigen::Matrix<Real, 6, Eigen::Dynamic> xv(6, n);
    xv.topRows<3>() = s.x();
    xv.bottomRows<3>() = s.v();
    Eigen::Matrix<Real, 6, Eigen::Dynamic> f = Eigen::Matrix<Real, 6, Eigen::Dynamic>::Zero(6, n);
    f.topRows<3>() = before;
    Points f_view = f.topRows<3>();
    ASSERT_NE(f_view.outerStride(), 3);
    net.accumulate({0, xv.topRows<3>(), xv.bottomRows<3>(), m}, f_view);
    EXPECT_TRUE(contiguous == f.topRows<3>()) << "damping " << damping;
    EXPECT_FALSE(contiguous == before) << "damping " << damping;  // the springs did add something
  }
}

// The whole acceleration (springs, then gravity adding m g and dividing by
// the masses in one pass) on both layouts: the contiguous one takes plain
// pointer loops, a strided view Eigen's; the same bits, over a buffer that
// held garbage (accelerations overwrites), with a pinned particle at 0.
TEST(ParticleSystem, AccelerationsOnContiguousAndStridedLayoutsAreTheSameBits) {
  std::mt19937_64 rng(12);
  const Index n = 20;
  const State s = testing::random_state(rng, n);
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  pinned[3] = true;
  ParticleSystem system(testing::random_masses(rng, n), pinned);
  system.add(std::make_shared<SpringNetwork>(testing::random_springs(rng, n, 60, 0.5), n));
  system.add(std::make_shared<UniformGravity>());
  Matrix3X contiguous(3, n);
  for (Index i = 0; i < n; ++i) contiguous.col(i) = testing::random_vec(rng);
  Eigen::Matrix<Real, 6, Eigen::Dynamic> xv(6, n);
  xv.topRows<3>() = s.x();
  xv.bottomRows<3>() = s.v();
  Eigen::Matrix<Real, 6, Eigen::Dynamic> a(6, n);
  a.topRows<3>() = contiguous;
  a.bottomRows<3>() = contiguous;
  system.accelerations(0, s.x(), s.v(), contiguous);
  Points a_view = a.topRows<3>();
  ASSERT_NE(a_view.outerStride(), 3);
  system.accelerations(0, xv.topRows<3>(), xv.bottomRows<3>(), a_view);
  EXPECT_TRUE(contiguous == a.topRows<3>());
  EXPECT_TRUE(contiguous.col(3).isZero());
  // What the force sum and the scaling give separately.
  Matrix3X f = Matrix3X::Zero(3, n);
  system.total_force(0, s.x(), s.v(), f);
  for (Index i = 0; i < n; ++i) {
    const Vec3 expected = f.col(i) * system.inverse_masses()[i];
    EXPECT_NEAR((contiguous.col(i) - expected).norm(), 0, 1e-12 * (1 + expected.norm())) << i;
  }
}

TEST(Spring, RejectsBadParametersNamingTheSpring) {
  auto message = [](std::vector<Spring> springs) {
    try {
      SpringNetwork net(std::move(springs), 3);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{0, 1, 1, 1, 0}, {2, 2, 1, 1, 0}}), "spring 1: both ends are particle 2");
  EXPECT_EQ(message({{0, 3, 1, 1, 0}}), "spring 0: particle index out of range [0, 3): (0, 3)");
  EXPECT_EQ(message({{0, 1, -1, 1, 0}}), "spring 0: stiffness: expected a finite value >= 0, got -1");
  EXPECT_EQ(message({{0, 1, 1, 1, -0.5}}), "spring 0: damping: expected a finite value >= 0, got -0.5");
  EXPECT_EQ(message({{0, 1, 1, 1, 0}}), "accepted");  // zero damping is valid
}

}  // namespace
}  // namespace odeval

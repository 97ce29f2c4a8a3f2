// Every force's analytic Jacobian against central finite differences.
#include "support/systems.hpp"

#include <gtest/gtest.h>

namespace odeval {
namespace {

// Dense 3N x 3N blocks of d f / d x and d f / d v.
struct DenseJacobian final : JacobianSink {
  explicit DenseJacobian(Index n) : dfdx(Eigen::MatrixXd::Zero(3 * n, 3 * n)), dfdv(dfdx) {}
  void add_position_block(Index r, Index c, const Mat3& b) override { dfdx.block<3, 3>(3 * r, 3 * c) += b; }
  void add_velocity_block(Index r, Index c, const Mat3& b) override { dfdv.block<3, 3>(3 * r, 3 * c) += b; }
  Eigen::MatrixXd dfdx, dfdv;
};

Eigen::VectorXd force_vector(const Force& force, const State& s, const VectorX& m) {
  Matrix3X f = Matrix3X::Zero(3, s.size());
  force.accumulate({0, s.x(), s.v(), m}, f);
  return Eigen::Map<Eigen::VectorXd>(f.data(), f.size());
}

// Central differences, column by column: x-part when velocity is false.
Eigen::MatrixXd finite_difference(const Force& force, const State& s, const VectorX& m, bool velocity) {
  const Index n3 = 3 * s.size();
  const Index offset = velocity ? n3 : 0;
  Eigen::MatrixXd J(n3, n3);
  for (Index c = 0; c < n3; ++c) {
    State plus = s, minus = s;
    const Real h = 1e-6 * std::max<Real>(1, std::abs(s.data()[offset + c]));
    plus.data()[offset + c] += h;
    minus.data()[offset + c] -= h;
    J.col(c) = (force_vector(force, plus, m) - force_vector(force, minus, m)) / (2 * h);
  }
  return J;
}

void expect_jacobian_matches(const Force& force, const State& s, const VectorX& m) {
  DenseJacobian analytic(s.size());
  force.add_jacobian({0, s.x(), s.v(), m}, analytic);
  for (bool velocity : {false, true}) {
    const Eigen::MatrixXd fd = finite_difference(force, s, m, velocity);
    const Eigen::MatrixXd& an = velocity ? analytic.dfdv : analytic.dfdx;
    const Real scale = std::max<Real>(fd.norm(), 1e-300);
    EXPECT_LT((an - fd).norm() / scale, 1e-6) << force.describe() << (velocity ? " d/dv" : " d/dx");
  }
}

TEST(Jacobian, DampedSpringsMatchFiniteDifferences) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Index n = 8;
    const State s = testing::random_state(rng, n);
    expect_jacobian_matches(SpringNetwork(testing::random_springs(rng, n, 16, 0.8), n), s,
                            testing::random_masses(rng, n));
  }
}

TEST(Jacobian, GravitationMatchesFiniteDifferences) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const Index n = 6;
    const State s = testing::random_state(rng, n);
    const VectorX m = testing::random_masses(rng, n);
    expect_jacobian_matches(Gravitation(1.0), s, m);
    expect_jacobian_matches(Gravitation(1.0, 0.3), s, m);
  }
}

TEST(Jacobian, DragMatchesFiniteDifferences) {
  std::mt19937_64 rng(9);
  const State s = testing::random_state(rng, 4);
  expect_jacobian_matches(LinearDrag(0.3), s, testing::random_masses(rng, 4));
}

TEST(Jacobian, UniformGravityHasNone) {
  DenseJacobian j(2);
  State s(2);
  const VectorX m = VectorX::Ones(2);
  UniformGravity().add_jacobian({0, s.x(), s.v(), m}, j);
  EXPECT_EQ(j.dfdx.norm() + j.dfdv.norm(), 0.0);
}

}  // namespace
}  // namespace odeval

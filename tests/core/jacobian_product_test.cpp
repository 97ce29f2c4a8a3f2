// The matrix-free Jacobian product against a central finite difference of the
// accelerations along the same direction.
#include <odeval/core/jacobian_product.hpp>

#include "support/systems.hpp"

#include <gtest/gtest.h>

namespace odeval {
namespace {

// (a(x + e dx, v + e dv) - a(x - e dx, v - e dv)) / (2 e): the directional
// derivative the product must equal, without any Jacobian code.
Matrix3X finite_difference(const ParticleSystem& system, const State& s, const Matrix3X& dx, const Matrix3X& dv) {
  const Real e = 1e-6;
  Matrix3X plus(3, s.size()), minus(3, s.size());
  system.accelerations(0, s.x() + e * dx, s.v() + e * dv, plus);
  system.accelerations(0, s.x() - e * dx, s.v() - e * dv, minus);
  return (plus - minus) / (2 * e);
}

TEST(JacobianProduct, MatchesFiniteDifferencesWithDampingDragGravitationAndAPin) {
  std::mt19937_64 rng(11);
  const Index n = 7;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<bool> pinned(n, false);
    pinned[2] = true;
    ParticleSystem system(testing::random_masses(rng, n), pinned);
    system.add(std::make_shared<SpringNetwork>(testing::random_springs(rng, n, 12, 0.8), n));
    system.add(std::make_shared<Gravitation>(1.0, 0.3));
    system.add(std::make_shared<LinearDrag>(0.3));
    const State s = testing::random_state(rng, n);
    const Matrix3X dx = Matrix3X::Random(3, n);
    const Matrix3X dv = Matrix3X::Random(3, n);
    Matrix3X da(3, n);
    acceleration_jacobian_product(system, 0, s, dx, dv, da);
    const Matrix3X fd = finite_difference(system, s, dx, dv);
    EXPECT_LT((da - fd).norm() / fd.norm(), 1e-6) << "trial " << trial;
    EXPECT_TRUE(da.col(2).isZero(0)) << "a pinned particle's acceleration never changes";
  }
}

TEST(JacobianProduct, OverwritesItsOutput) {
  ParticleSystem system(VectorX::Ones(2));
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 2.0, 1.0, 0.0}}, 2));
  State s(2);
  s.x().col(1) = Vec3(1.5, 0, 0);
  Matrix3X da = Matrix3X::Constant(3, 2, 42);
  acceleration_jacobian_product(system, 0, s, Matrix3X::Zero(3, 2), Matrix3X::Zero(3, 2), da);
  EXPECT_TRUE(da.isZero(0));
}

}  // namespace
}  // namespace odeval

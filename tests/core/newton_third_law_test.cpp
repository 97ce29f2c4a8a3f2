// Internal forces sum to zero: the basis of momentum conservation.
#include "support/systems.hpp"

#include <gtest/gtest.h>

namespace odeval {
namespace {

// |sum_i f_i| relative to sum_i |f_i|.
Real net_force_ratio(const Force& force, const State& s, const VectorX& m) {
  Matrix3X f = Matrix3X::Zero(3, s.size());
  force.accumulate({0, s.x(), s.v(), m}, f);
  return f.rowwise().sum().norm() / f.colwise().norm().sum();
}

TEST(NewtonThirdLaw, RandomDampedSpringNetworksExertNoNetForce) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 20; ++trial) {
    const Index n = 30;
    const State s = testing::random_state(rng, n);
    const VectorX m = testing::random_masses(rng, n);
    const SpringNetwork net(testing::random_springs(rng, n, 90, 0.7), n);
    EXPECT_LT(net_force_ratio(net, s, m), 1e-14) << "trial " << trial;
  }
}

TEST(NewtonThirdLaw, RandomNBodySetsExertNoNetForce) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const Index n = 25;
    const State s = testing::random_state(rng, n);
    const VectorX m = testing::random_masses(rng, n);
    EXPECT_LT(net_force_ratio(Gravitation(1.0), s, m), 1e-14) << "trial " << trial;
    EXPECT_LT(net_force_ratio(Gravitation(1.0, 0.1), s, m), 1e-14) << "trial " << trial;
  }
}

}  // namespace
}  // namespace odeval

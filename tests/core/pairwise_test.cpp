// The pair loops that Newtonian gravitation runs (forces/pairwise.hpp) visit
// every unordered pair exactly once: N (N - 1) / 2 evaluations of the pair
// law per force, potential or Jacobian evaluation. Counted, not timed.
#include "support/systems.hpp"

#include <odeval/core/forces/pairwise.hpp>

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace odeval {
namespace {

// A pair law that records which pairs it saw. Particle k has mass k + 1, so
// the masses name the pair.
struct CountingPair {
  using Scalar = Real;
  std::multiset<std::pair<int, int>>* seen;
  void record(Real mi, Real mj) const { seen->insert({static_cast<int>(mi) - 1, static_cast<int>(mj) - 1}); }
  [[nodiscard]] Vec3 force(const Vec3& d, Real mi, Real mj) const {
    record(mi, mj);
    return d;
  }
  [[nodiscard]] Real potential(const Vec3& /*d*/, Real mi, Real mj) const {
    record(mi, mj);
    return 1;
  }
  [[nodiscard]] Mat3 stiffness(const Vec3& /*d*/, Real mi, Real mj) const {
    record(mi, mj);
    return Mat3::Identity();
  }
};

class NullSink final : public JacobianSink {
 public:
  long blocks = 0;
  void add_position_block(Index, Index, const Mat3&) override { ++blocks; }
  void add_velocity_block(Index, Index, const Mat3&) override { ++blocks; }
};

void expect_every_pair_once(const std::multiset<std::pair<int, int>>& seen, int n) {
  EXPECT_EQ(static_cast<long>(seen.size()), static_cast<long>(n) * (n - 1) / 2);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) EXPECT_EQ(seen.count({i, j}), 1u) << i << ", " << j;
  }
}

TEST(PairLoops, EvaluateEachUnorderedPairOnce) {
  std::mt19937_64 rng(5);
  for (int n : {1, 2, 3, 17, 100}) {
    SCOPED_TRACE(n);
    VectorX mass(n);
    for (int k = 0; k < n; ++k) mass[k] = k + 1;
    const State s = testing::random_state(rng, n);
    const ForceInput in{0, s.x(), s.v(), mass};
    std::multiset<std::pair<int, int>> seen;
    Matrix3X f = Matrix3X::Zero(3, n);
    accumulate_pairs(CountingPair{&seen}, in, f);
    expect_every_pair_once(seen, n);
    seen.clear();
    EXPECT_EQ(pair_potential(CountingPair{&seen}, in), static_cast<Real>(n) * (n - 1) / 2);
    expect_every_pair_once(seen, n);
    seen.clear();
    NullSink sink;
    add_pair_jacobian(CountingPair{&seen}, in, sink);
    expect_every_pair_once(seen, n);
    EXPECT_EQ(sink.blocks, 4L * n * (n - 1) / 2);  // (i, j), (i, i), (j, i), (j, j)
    // Each pair's force lands on both bodies with opposite signs: with
    // force(d) = d, f_i = sum_j (x_j - x_i), and the forces sum to zero.
    for (int i = 0; i < n; ++i) {
      Vec3 expected = Vec3::Zero();
      for (int j = 0; j < n; ++j) expected += s.x().col(j) - s.x().col(i);
      EXPECT_LE((f.col(i) - expected).norm(), 1e-12 * (1 + expected.norm()));
    }
  }
}

}  // namespace
}  // namespace odeval

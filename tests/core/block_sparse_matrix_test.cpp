// The block matrix of the implicit steps (integrators/block_sparse_matrix.hpp)
// against the dense matrix it stands for: its product, its diagonal, its row
// sums of |A - I| and its compressed-column copy, on a random pattern with
// repeated coordinates.
#include <odeval/core/integrators/block_sparse_matrix.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace odeval {
namespace {

class BlockSparse : public ::testing::Test {
 protected:
  static constexpr Index kBlocks = 7;

  void SetUp() override {
    std::mt19937 random(20261214);
    std::uniform_int_distribution<Index> index(0, kBlocks - 1);
    std::uniform_real_distribution<Real> value(-2, 2);
    for (int k = 0; k < 25; ++k) coords.emplace_back(index(random), index(random));
    coords.emplace_back(coords.front());  // a repeat: it shares the first block
    matrix.set_pattern(kBlocks, coords, slot);
    matrix.set_identity();
    dense = Eigen::MatrixXd::Identity(3 * kBlocks, 3 * kBlocks);
    for (std::size_t k = 0; k < coords.size(); ++k) {
      Mat3 b;
      for (Index e = 0; e < 9; ++e) b(e % 3, e / 3) = value(random);
      matrix.block(slot[k]) += b;
      dense.block<3, 3>(3 * coords[k].first, 3 * coords[k].second) += b;
    }
    x = VectorX::NullaryExpr(3 * kBlocks, [&] { return value(random); });
  }

  std::vector<std::pair<Index, Index>> coords;
  std::vector<Index> slot;
  BlockSparseMatrix matrix;
  Eigen::MatrixXd dense;
  VectorX x;
};

TEST_F(BlockSparse, RepeatedCoordinatesShareABlockAndEveryDiagonalIsStored) {
  EXPECT_EQ(slot.front(), slot.back());
  std::vector<std::pair<Index, Index>> distinct(coords);
  for (Index i = 0; i < kBlocks; ++i) distinct.emplace_back(i, i);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_EQ(matrix.blocks(), static_cast<Index>(distinct.size()));
}

TEST_F(BlockSparse, ProductIsTheDenseProduct) {
  VectorX y(3 * kBlocks);
  matrix.multiply(x, y);
  const VectorX expected = dense * x;
  for (Index k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-14 * (1 + std::abs(expected[k]))) << k;
}

TEST_F(BlockSparse, DiagonalAndRowSumsOfTheDistanceToIdentity) {
  VectorX d;
  matrix.diagonal(d);
  VectorX sums;
  matrix.off_identity_row_sums(sums);
  const Eigen::MatrixXd off = dense - Eigen::MatrixXd::Identity(3 * kBlocks, 3 * kBlocks);
  for (Index k = 0; k < 3 * kBlocks; ++k) {
    EXPECT_DOUBLE_EQ(d[k], dense(k, k)) << k;
    EXPECT_NEAR(sums[k], off.row(k).cwiseAbs().sum(), 1e-14) << k;
  }
}

TEST_F(BlockSparse, CompressedCopyHoldsTheSameEntriesAndFollowsNewValues) {
  Eigen::SparseMatrix<Real> compressed;
  EXPECT_TRUE(matrix.to_compressed(compressed));  // a new pattern
  EXPECT_TRUE(compressed.isCompressed());
  EXPECT_EQ(Eigen::MatrixXd(compressed), dense);
  matrix.block(slot[3]) *= 2;
  dense.block<3, 3>(3 * coords[3].first, 3 * coords[3].second) *= 2;
  EXPECT_FALSE(matrix.to_compressed(compressed));  // values only
  // Both scaled the whole block, identity and every contribution included.
  EXPECT_EQ(Eigen::MatrixXd(compressed), dense);
}

}  // namespace
}  // namespace odeval

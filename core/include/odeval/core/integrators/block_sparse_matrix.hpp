#pragma once
// A square sparse matrix of 3 x 3 blocks, stored by block rows (block CSR):
// the layout of a particle system's Newton matrix, where every nonzero is a
// block coupling two particles' three components.
//
// Why not Eigen's scalar SparseMatrix: the implicit steps spend most of
// their time in matrix-vector products inside BiCGSTAB, and a scalar
// compressed-column product reads one row index per value and scatters into
// the result; by blocks it reads one column index per nine values and
// accumulates each block row in registers (measured on the 16 x 16 cloth:
// the product costs about a third). A compressed-column copy is made on
// demand for the sparse LU, through an index map fixed with the pattern, so
// refreshing it allocates nothing.

#include <odeval/core/real.hpp>

#include <Eigen/SparseCore>

#include <utility>
#include <vector>

namespace odeval {

class BlockSparseMatrix {
 public:
  using Block = Eigen::Map<Mat3>;
  using ConstBlock = Eigen::Map<const Mat3>;

  // Sets the pattern of an n x n block matrix from block coordinates (row,
  // col); repeated coordinates share one block, and every diagonal block is
  // part of the pattern. Writes in slot[k] the block index of coords[k].
  // Every value becomes 0.
  void set_pattern(Index n, const std::vector<std::pair<Index, Index>>& coords, std::vector<Index>& slot);

  [[nodiscard]] Index block_rows() const { return n_; }
  [[nodiscard]] Index blocks() const { return static_cast<Index>(column_.size()); }

  [[nodiscard]] Block block(Index k) { return Block(values_.data() + 9 * k); }
  [[nodiscard]] ConstBlock block(Index k) const { return ConstBlock(values_.data() + 9 * k); }

  // Every block 0, the diagonal blocks the identity.
  void set_identity();

  // y = A x on vectors of 3n components; x and y must not alias.
  void multiply(const VectorX& x, VectorX& y) const;

  // The scalar diagonal, and each scalar row's sum of |A - I|.
  void diagonal(VectorX& d) const;
  void off_identity_row_sums(VectorX& sums) const;

  // The same matrix in Eigen's compressed-column form (for SparseLU). The
  // first call after set_pattern builds the pattern; later calls copy the
  // values only. Returns true when the pattern is new (a symbolic analysis
  // of it is then due).
  bool to_compressed(Eigen::SparseMatrix<Real>& out);

 private:
  Index n_ = 0;
  std::vector<Index> row_start_;          // block row i holds blocks row_start_[i] .. row_start_[i + 1] - 1
  std::vector<Index> column_;             // block column of each block
  std::vector<Index> diagonal_;           // block index of each row's diagonal block
  std::vector<Real> values_;              // nine per block, column-major as Mat3
  std::vector<Index> compressed_source_;  // for each compressed value, its place in values_
  bool compressed_pattern_ready_ = false;
};

}  // namespace odeval

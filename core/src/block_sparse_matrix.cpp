#include <odeval/core/integrators/block_sparse_matrix.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace odeval {

void BlockSparseMatrix::set_pattern(Index n, const std::vector<std::pair<Index, Index>>& coords,
                                    std::vector<Index>& slot) {
  n_ = n;
  std::vector<std::pair<Index, Index>> sorted;
  sorted.reserve(coords.size() + static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) sorted.emplace_back(i, i);
  for (const auto& [row, col] : coords) {
    if (row < 0 || row >= n || col < 0 || col >= n) throw std::out_of_range("BlockSparseMatrix: block out of range");
    sorted.emplace_back(row, col);
  }
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());

  row_start_.assign(static_cast<std::size_t>(n + 1), 0);
  column_.resize(sorted.size());
  diagonal_.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const auto [row, col] = sorted[k];
    ++row_start_[static_cast<std::size_t>(row + 1)];
    column_[k] = col;
    if (row == col) diagonal_[static_cast<std::size_t>(row)] = static_cast<Index>(k);
  }
  for (Index i = 0; i < n; ++i) row_start_[static_cast<std::size_t>(i + 1)] += row_start_[static_cast<std::size_t>(i)];

  slot.resize(coords.size());
  for (std::size_t k = 0; k < coords.size(); ++k) {
    const auto [row, col] = coords[k];
    const auto first = column_.begin() + row_start_[static_cast<std::size_t>(row)];
    const auto last = column_.begin() + row_start_[static_cast<std::size_t>(row + 1)];
    slot[k] = static_cast<Index>(std::lower_bound(first, last, col) - column_.begin());
  }
  values_.assign(9 * sorted.size(), Real{0});
  compressed_pattern_ready_ = false;
}

void BlockSparseMatrix::set_identity() {
  std::fill(values_.begin(), values_.end(), Real{0});
  for (Index k : diagonal_) block(k).setIdentity();
}

void BlockSparseMatrix::multiply(const VectorX& x, VectorX& y) const {
  for (Index i = 0; i < n_; ++i) {
    Vec3 sum = Vec3::Zero();
    for (Index k = row_start_[static_cast<std::size_t>(i)]; k < row_start_[static_cast<std::size_t>(i + 1)]; ++k) {
      sum.noalias() += block(k) * x.segment<3>(3 * column_[static_cast<std::size_t>(k)]);
    }
    y.segment<3>(3 * i) = sum;
  }
}

void BlockSparseMatrix::diagonal(VectorX& d) const {
  d.resize(3 * n_);
  for (Index i = 0; i < n_; ++i) d.segment<3>(3 * i) = block(diagonal_[static_cast<std::size_t>(i)]).diagonal();
}

void BlockSparseMatrix::off_identity_row_sums(VectorX& sums) const {
  sums.setZero(3 * n_);
  for (Index i = 0; i < n_; ++i) {
    Vec3 sum = Vec3::Zero();
    for (Index k = row_start_[static_cast<std::size_t>(i)]; k < row_start_[static_cast<std::size_t>(i + 1)]; ++k) {
      const ConstBlock b = block(k);
      sum += b.col(0).cwiseAbs() + b.col(1).cwiseAbs() + b.col(2).cwiseAbs();
    }
    // The diagonal block counted |d|; |A - I| has |d - 1| there.
    const Vec3 d = block(diagonal_[static_cast<std::size_t>(i)]).diagonal();
    sums.segment<3>(3 * i) = sum - d.cwiseAbs() + (d - Vec3::Ones()).cwiseAbs();
  }
}

bool BlockSparseMatrix::to_compressed(Eigen::SparseMatrix<Real>& out) {
  const bool fresh = !compressed_pattern_ready_;
  if (fresh) {
    // Column 3j + s of the scalar matrix holds, for every block (i, j) in
    // increasing i, the three rows 3i + r: the block rows transposed.
    using Storage = Eigen::SparseMatrix<Real>::StorageIndex;
    const auto blocks_total = static_cast<std::size_t>(blocks());
    std::vector<Index> in_column(static_cast<std::size_t>(n_ + 1), 0);
    for (Index col : column_) ++in_column[static_cast<std::size_t>(col + 1)];
    for (Index j = 0; j < n_; ++j) in_column[static_cast<std::size_t>(j + 1)] += in_column[static_cast<std::size_t>(j)];
    std::vector<Index> by_column(blocks_total);  // block indices grouped by block column, rows increasing
    std::vector<Index> fill(in_column.begin(), in_column.end() - 1);
    for (Index i = 0; i < n_; ++i) {
      for (Index k = row_start_[static_cast<std::size_t>(i)]; k < row_start_[static_cast<std::size_t>(i + 1)]; ++k) {
        by_column[static_cast<std::size_t>(fill[static_cast<std::size_t>(column_[static_cast<std::size_t>(k)])]++)] = k;
      }
    }
    std::vector<Index> row_of(blocks_total);
    for (Index i = 0; i < n_; ++i) {
      for (Index k = row_start_[static_cast<std::size_t>(i)]; k < row_start_[static_cast<std::size_t>(i + 1)]; ++k) {
        row_of[static_cast<std::size_t>(k)] = i;
      }
    }
    out.resize(3 * n_, 3 * n_);
    out.resizeNonZeros(9 * blocks());
    compressed_source_.resize(9 * blocks_total);
    Storage* outer = out.outerIndexPtr();
    Storage* inner = out.innerIndexPtr();
    Index next = 0;
    outer[0] = 0;
    for (Index j = 0; j < n_; ++j) {
      for (Index s = 0; s < 3; ++s) {
        for (Index p = in_column[static_cast<std::size_t>(j)]; p < in_column[static_cast<std::size_t>(j + 1)]; ++p) {
          const Index k = by_column[static_cast<std::size_t>(p)];
          for (Index r = 0; r < 3; ++r) {
            inner[next] = static_cast<Storage>(3 * row_of[static_cast<std::size_t>(k)] + r);
            compressed_source_[static_cast<std::size_t>(next)] = 9 * k + 3 * s + r;  // Mat3 is column-major
            ++next;
          }
        }
        outer[3 * j + s + 1] = static_cast<Storage>(next);
      }
    }
    compressed_pattern_ready_ = true;
  }
  Real* values = out.valuePtr();
  for (std::size_t k = 0; k < compressed_source_.size(); ++k) {
    values[k] = values_[static_cast<std::size_t>(compressed_source_[k])];
  }
  return fresh;
}

}  // namespace odeval

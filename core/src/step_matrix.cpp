#include <odeval/core/integrators/step_matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace odeval {

void StepMatrix::begin(const ParticleSystem& system, Real cv, Real cx) {
  const Index n = system.size();
  if (n != n_) {
    n_ = n;
    Index blocks = 0;
    for (const auto& f : system.forces()) blocks += f->jacobian_blocks(n);
    dense_ = n <= kTinyLimit || (n <= kDenseLimit && 4 * blocks >= n * n);
    sparse_lu_ready_ = false;
    if (dense_) {
      dense_matrix_.resize(3 * n, 3 * n);
    } else {
      triplets_.reserve(static_cast<std::size_t>(3 * n + 18 * blocks));  // position and velocity blocks
    }
    rhs_.resize(3 * n);
    solution_.resize(3 * n);
  }
  inverse_mass_ = system.inverse_masses();
  cv_ = cv;
  cx_ = cx;
  sink_.owner = this;
  if (dense_) {
    dense_matrix_.setIdentity();
    return;
  }
  triplets_.clear();
  next_block_ = 0;
  pattern_broken_ = false;
  if (reuse_pattern_) {
    Real* values = sparse_.valuePtr();
    std::fill(values, values + sparse_.nonZeros(), Real{0});
    for (Index slot : diagonal_slots_) values[slot] = 1;
  } else {
    for (Index k = 0; k < 3 * n; ++k) triplets_.emplace_back(k, k, Real{1});
  }
}

void StepMatrix::add(Index row, Index col, Real c, const Mat3& block) {
  const Real w = inverse_mass_[row];
  if (w == 0) return;  // a pinned row stays the identity
  const Mat3 b = (-c * w) * block;
  if (dense_) {
    dense_matrix_.block<3, 3>(3 * row, 3 * col) += b;
    return;
  }
  if (reuse_pattern_ && !pattern_broken_) {
    if (next_block_ < slots_.size() && slots_[next_block_].row == row && slots_[next_block_].col == col) {
      Real* values = sparse_.valuePtr();
      for (int s = 0; s < 3; ++s) {
        const Index start = slots_[next_block_].start[static_cast<std::size_t>(s)];
        for (int r = 0; r < 3; ++r) values[start + r] += b(r, s);
      }
      ++next_block_;
      return;
    }
    pattern_broken_ = true;  // finish() rebuilds from the triplets of this assembly
  }
  // Zeros too: the pattern then depends on the forces' structure only, and
  // the sparse LU's symbolic analysis stays valid from step to step.
  for (int r = 0; r < 3; ++r) {
    for (int s = 0; s < 3; ++s) triplets_.emplace_back(3 * row + r, 3 * col + s, b(r, s));
  }
}

bool StepMatrix::finish() {
  if (dense_) {
    coupling_ = (dense_matrix_ - Eigen::MatrixXd::Identity(3 * n_, 3 * n_)).cwiseAbs().rowwise().sum().maxCoeff();
    dense_lu_.compute(dense_matrix_);
    return true;
  }
  if (reuse_pattern_ && (pattern_broken_ || next_block_ != slots_.size())) {
    // The forces emitted other blocks than last time: assemble this Jacobian
    // again from scratch, with triplets for every block.
    reuse_pattern_ = false;
    sparse_lu_ready_ = false;
    return false;
  }
  if (!reuse_pattern_) {
    // setFromTriplets sums the blocks that several forces (or both ends of a
    // spring) contribute to one entry.
    sparse_.resize(3 * n_, 3 * n_);
    sparse_.setFromTriplets(triplets_.begin(), triplets_.end());
    record_slots();
  }
  row_sums_.setZero(3 * n_);
  for (Index c = 0; c < sparse_.outerSize(); ++c) {
    for (Sparse::InnerIterator it(sparse_, c); it; ++it) {
      row_sums_[it.row()] += std::abs(it.value() - (it.row() == it.col() ? 1 : 0));
    }
  }
  coupling_ = row_sums_.maxCoeff();
  factored_ = false;
  direct_ = coupling_ > kIterativeCouplingLimit;
  if (!direct_) {
    inverse_diagonal_.resize(3 * n_);
    for (Index k = 0; k < 3 * n_; ++k) {
      const Real d = sparse_.coeff(k, k);
      inverse_diagonal_[k] = d != 0 ? 1 / d : 1;
    }
  }
  return true;
}

void StepMatrix::record_slots() {
  // The triplets hold the identity first, then 9 entries per block in the
  // order the blocks arrived.
  const auto find = [&](Index r, Index c) {
    const int* rows = sparse_.innerIndexPtr();
    const int* first = rows + sparse_.outerIndexPtr()[c];
    const int* last = rows + sparse_.outerIndexPtr()[c + 1];
    return static_cast<Index>(std::lower_bound(first, last, static_cast<int>(r)) - rows);
  };
  diagonal_slots_.clear();
  for (Index k = 0; k < 3 * n_; ++k) diagonal_slots_.push_back(find(k, k));
  slots_.clear();
  for (std::size_t k = static_cast<std::size_t>(3 * n_); k < triplets_.size(); k += 9) {
    const Index row = triplets_[k].row() / 3;
    const Index col = triplets_[k].col() / 3;
    BlockSlot slot{row, col, {}};
    for (int s = 0; s < 3; ++s) slot.start[static_cast<std::size_t>(s)] = find(3 * row, 3 * col + s);
    slots_.push_back(slot);
  }
  reuse_pattern_ = true;
}

bool StepMatrix::solve(ConstPoints r, Points y, Real accuracy) {
  const Index n = r.cols();
  Eigen::Map<Matrix3X>(rhs_.data(), 3, n) = r;
  const auto finite = [&] { return solution_.allFinite(); };
  why_.clear();
  if (dense_) {
    method_ = "dense LU";
    // PartialPivLU does not report singularity: check the pivots.
    const auto& lu = dense_lu_.matrixLU();
    const Real largest = lu.diagonal().cwiseAbs().maxCoeff();
    const Real smallest = lu.diagonal().cwiseAbs().minCoeff();
    if (!(smallest > largest * 1e-15)) {
      why_ = "the step matrix is singular (dense LU pivot " + std::to_string(smallest) + ")";
      return false;
    }
    solution_ = dense_lu_.solve(rhs_);
  } else {
    if (!direct_) {
      method_ = "BiCGSTAB";
      // BiCGSTAB's tolerance is relative to |r|; J is close to I where this
      // solver is used, so a residual below `accuracy` means an error about
      // as small.
      const Real norm = rhs_.norm();
      const Real tolerance = norm > 0 ? std::clamp(accuracy / norm, Real{1e-14}, Real{1e-3}) : Real{1e-14};
      const bool converged = solve_iterative(tolerance, 50);
      // Near a singular matrix the Krylov solver may stall; a direct
      // factorisation does not. The rest of this matrix's solves go direct.
      if (!converged || !finite()) direct_ = true;
    }
    if (direct_ && !solve_direct()) return false;
  }
  if (!finite()) {
    why_ = std::string("the ") + method_ + " solve of the step matrix gave non-finite values";
    return false;
  }
  y = Eigen::Map<const Matrix3X>(solution_.data(), 3, n);
  return true;
}

bool StepMatrix::solve_iterative(Real tolerance, int max_iterations) {
  // Preconditioned BiCGSTAB (van der Vorst 1992) from x = 0, with a restart
  // when r0 and r become orthogonal, as Eigen's: the same iterates, on work
  // vectors kept from solve to solve.
  const Index m = rhs_.size();
  for (VectorX* w : {&r_, &r0_, &p_, &v_, &s_, &t_, &y_, &z_}) w->resize(m);
  VectorX& x = solution_;
  x.setZero();
  const Real rhs_norm2 = rhs_.squaredNorm();
  if (rhs_norm2 == 0) return true;
  r_ = rhs_;
  r0_ = r_;
  Real r0_norm2 = r0_.squaredNorm();
  const Real tolerance2 = tolerance * tolerance * rhs_norm2;
  const Real eps2 = std::numeric_limits<Real>::epsilon() * std::numeric_limits<Real>::epsilon();
  Real rho = 1, alpha = 1, w = 1;
  v_.setZero();
  p_.setZero();
  int restarts = 0;
  for (int i = 0; r_.squaredNorm() > tolerance2 && i < max_iterations; ++i) {
    const Real rho_old = rho;
    rho = r0_.dot(r_);
    if (std::abs(rho) < eps2 * r0_norm2) {
      // r0 and r are (nearly) orthogonal: restart from the current x.
      r_.noalias() = rhs_ - sparse_ * x;
      r0_ = r_;
      rho = r0_norm2 = r_.squaredNorm();
      if (restarts++ == 0) i = 0;
    }
    const Real beta = (rho / rho_old) * (alpha / w);
    p_ = r_ + beta * (p_ - w * v_);
    y_ = inverse_diagonal_.cwiseProduct(p_);
    v_.noalias() = sparse_ * y_;
    alpha = rho / r0_.dot(v_);
    s_ = r_ - alpha * v_;
    z_ = inverse_diagonal_.cwiseProduct(s_);
    t_.noalias() = sparse_ * z_;
    const Real t_norm2 = t_.squaredNorm();
    w = t_norm2 > 0 ? t_.dot(s_) / t_norm2 : 0;
    x += alpha * y_ + w * z_;
    r_ = s_ - w * t_;
  }
  return r_.squaredNorm() <= tolerance2;
}

bool StepMatrix::solve_direct() {
  method_ = "sparse LU";
  if (!factored_) {
    if (!sparse_lu_ready_) {
      sparse_lu_.analyzePattern(sparse_);
      sparse_lu_ready_ = true;
    }
    sparse_lu_.factorize(sparse_);
    if (sparse_lu_.info() != Eigen::Success) {
      why_ = "the step matrix is singular (sparse LU: " + sparse_lu_.lastErrorMessage() + ")";
      return false;
    }
    factored_ = true;
  }
  solution_ = sparse_lu_.solve(rhs_);
  return true;
}

}  // namespace odeval

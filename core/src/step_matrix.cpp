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
    symmetric_ready_ = false;
    reuse_pattern_ = false;  // another system: its own pattern
    if (dense_) {
      dense_matrix_.resize(3 * n, 3 * n);
    } else {
      new_coords_.reserve(static_cast<std::size_t>(2 * blocks));  // position and velocity blocks
      new_blocks_.reserve(static_cast<std::size_t>(2 * blocks));
    }
    rhs_.resize(3 * n);
    solution_.resize(3 * n);
    symmetric_rhs_.resize(3 * n);
    check_.resize(3 * n);
  }
  inverse_mass_ = system.inverse_masses();
  cv_ = cv;
  cx_ = cx;
  sink_.owner = this;
  if (dense_) {
    dense_matrix_.setIdentity();
    return;
  }
  new_coords_.clear();
  new_blocks_.clear();
  next_block_ = 0;
  pattern_broken_ = false;
  if (reuse_pattern_) sparse_.set_identity();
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
      sparse_.block(slots_[next_block_].block) += b;
      ++next_block_;
      return;
    }
    pattern_broken_ = true;  // finish() asks for this assembly again, from scratch
    return;
  }
  // Zero blocks too: the pattern then depends on the forces' structure only,
  // and the sparse LU's symbolic analysis stays valid from step to step.
  new_coords_.emplace_back(row, col);
  new_blocks_.push_back(b);
}

bool StepMatrix::finish() {
  if (dense_) {
    coupling_ = (dense_matrix_ - Eigen::MatrixXd::Identity(3 * n_, 3 * n_)).cwiseAbs().rowwise().sum().maxCoeff();
    return true;  // factored by assemble()
  }
  if (reuse_pattern_ && (pattern_broken_ || next_block_ != slots_.size())) {
    // The forces emitted other blocks than last time: assemble this Jacobian
    // again from scratch, collecting every block.
    reuse_pattern_ = false;
    sparse_lu_ready_ = false;
    symmetric_ready_ = false;
    return false;
  }
  if (!reuse_pattern_) record_pattern();
  sparse_.off_identity_row_sums(row_sums_);
  coupling_ = row_sums_.maxCoeff();
  factors_ = Factors::none;
  direct_ = coupling_ > kIterativeCouplingLimit;
  if (!direct_) {
    sparse_.diagonal(inverse_diagonal_);
    for (Index k = 0; k < 3 * n_; ++k) {
      const Real d = inverse_diagonal_[k];
      inverse_diagonal_[k] = d != 0 ? 1 / d : 1;
    }
  }
  return true;
}

void StepMatrix::record_pattern() {
  // Blocks that several forces (or both ends of a spring) contribute to one
  // place share a block: the values are summed there.
  sparse_.set_pattern(n_, new_coords_, new_slots_);
  sparse_.set_identity();
  slots_.clear();
  for (std::size_t k = 0; k < new_coords_.size(); ++k) {
    slots_.push_back({new_coords_[k].first, new_coords_[k].second, new_slots_[k]});
    sparse_.block(new_slots_[k]) += new_blocks_[k];
  }
  reuse_pattern_ = true;
  sparse_lu_ready_ = false;
  symmetric_ready_ = false;
}

bool StepMatrix::solve(ConstPoints r, Points y, Real accuracy) {
  ++work_.solves;
  why_.clear();
  // A direct solve's factorisation is timed as a factorisation, not as part
  // of the solve (a BiCGSTAB solve that falls back to the LU, rarely, still
  // includes it).
  if (!dense_ && direct_ && factors_ == Factors::none && !factor_direct()) return false;
  return solve_timer_.run([&] { return solve_untimed(r, y, accuracy); });
}

bool StepMatrix::solve_untimed(ConstPoints r, Points y, Real accuracy) {
  const Index n = r.cols();
  Eigen::Map<Matrix3X>(rhs_.data(), 3, n) = r;
  const auto finite = [&] { return solution_.allFinite(); };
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
      sparse_.multiply(x, r_);
      r_ = rhs_ - r_;
      r0_ = r_;
      rho = r0_norm2 = r_.squaredNorm();
      if (restarts++ == 0) i = 0;
    }
    const Real beta = (rho / rho_old) * (alpha / w);
    p_ = r_ + beta * (p_ - w * v_);
    y_ = inverse_diagonal_.cwiseProduct(p_);
    sparse_.multiply(y_, v_);
    alpha = rho / r0_.dot(v_);
    s_ = r_ - alpha * v_;
    z_ = inverse_diagonal_.cwiseProduct(s_);
    sparse_.multiply(z_, t_);
    const Real t_norm2 = t_.squaredNorm();
    w = t_norm2 > 0 ? t_.dot(s_) / t_norm2 : 0;
    x += alpha * y_ + w * z_;
    r_ = s_ - w * t_;
  }
  return r_.squaredNorm() <= tolerance2;
}

bool StepMatrix::factor_direct() {
  if (sparse_.to_compressed(compressed_)) {
    sparse_lu_ready_ = false;
    symmetric_ready_ = false;
  }
  // Only the definite part is symmetric by construction; the exact
  // Jacobian of a damped spring is not.
  if (definite_ && factor([&] { return factor_symmetric(); })) {
    factors_ = Factors::symmetric;
    return true;
  }
  if (!factor([&] { return factor_lu(); })) return false;
  factors_ = Factors::lu;
  return true;
}

bool StepMatrix::solve_direct() {
  if (factors_ == Factors::none && !factor_direct()) return false;
  if (factors_ == Factors::symmetric) {
    method_ = "sparse LDLT";
    if (solve_symmetric()) return true;
    // Not accurate enough on this right-hand side: the LU, for the rest of
    // this assembly.
    if (!factor([&] { return factor_lu(); })) return false;
    factors_ = Factors::lu;
  }
  method_ = "sparse LU";
  solution_ = sparse_lu_.solve(rhs_);
  return true;
}

bool StepMatrix::factor_lu() {
  if (!sparse_lu_ready_) {
    sparse_lu_.analyzePattern(compressed_);
    sparse_lu_ready_ = true;
  }
  sparse_lu_.factorize(compressed_);
  if (sparse_lu_.info() != Eigen::Success) {
    method_ = "sparse LU";
    why_ = "the step matrix is singular (sparse LU: " + sparse_lu_.lastErrorMessage() + ")";
    return false;
  }
  return true;
}

bool StepMatrix::factor_symmetric() {
  // M J: row i of J times m_i, so that block (i, j) is -(cv D + cx K)_ij
  // and (j, i) its transpose. A pinned row of J is the identity already;
  // a pinned column (a free particle's coupling to a pinned one) goes to
  // the right-hand side (solve_symmetric), as dv = r there.
  if (!symmetric_ready_) symmetric_ = compressed_;
  const Real* a = compressed_.valuePtr();
  Real* b = symmetric_.valuePtr();
  const auto* outer = compressed_.outerIndexPtr();
  const auto* inner = compressed_.innerIndexPtr();
  for (Index col = 0; col < 3 * n_; ++col) {
    const bool pinned_column = inverse_mass_[col / 3] == 0;
    for (auto k = outer[col]; k < outer[col + 1]; ++k) {
      const Real w = inverse_mass_[inner[k] / 3];
      b[k] = w == 0 ? a[k] : pinned_column ? 0 : a[k] / w;
    }
  }
  if (!symmetric_ready_) {
    symmetric_ldlt_.analyzePattern(symmetric_);
    symmetric_ready_ = true;
  }
  symmetric_ldlt_.factorize(symmetric_);
  return symmetric_ldlt_.info() == Eigen::Success;
}

bool StepMatrix::solve_symmetric() {
  // M (r - J_pinned-columns r_pinned) on the free rows, r on the pinned.
  symmetric_rhs_ = rhs_;
  const Real* a = compressed_.valuePtr();
  const auto* outer = compressed_.outerIndexPtr();
  const auto* inner = compressed_.innerIndexPtr();
  for (Index col = 0; col < 3 * n_; ++col) {
    if (inverse_mass_[col / 3] != 0) continue;
    for (auto k = outer[col]; k < outer[col + 1]; ++k) {
      if (inner[k] != col) symmetric_rhs_[inner[k]] -= a[k] * rhs_[col];
    }
  }
  for (Index row = 0; row < 3 * n_; ++row) {
    const Real w = inverse_mass_[row / 3];
    if (w != 0) symmetric_rhs_[row] /= w;
  }
  solution_ = symmetric_ldlt_.solve(symmetric_rhs_);
  // The check: the normwise backward error against J itself, with
  // |J| <= 1 + coupling() (max norm).
  sparse_.multiply(solution_, check_);
  const Real error = (check_ - rhs_).lpNorm<Eigen::Infinity>();
  const Real scale = (1 + coupling_) * solution_.lpNorm<Eigen::Infinity>() + rhs_.lpNorm<Eigen::Infinity>();
  return error <= kSymmetricBackwardError * scale;
}

}  // namespace odeval

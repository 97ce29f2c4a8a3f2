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
    reuse_pattern_ = false;  // another system: its own pattern
    if (dense_) {
      dense_matrix_.resize(3 * n, 3 * n);
    } else {
      new_coords_.reserve(static_cast<std::size_t>(2 * blocks));  // position and velocity blocks
      new_blocks_.reserve(static_cast<std::size_t>(2 * blocks));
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
    dense_lu_.compute(dense_matrix_);
    return true;
  }
  if (reuse_pattern_ && (pattern_broken_ || next_block_ != slots_.size())) {
    // The forces emitted other blocks than last time: assemble this Jacobian
    // again from scratch, collecting every block.
    reuse_pattern_ = false;
    sparse_lu_ready_ = false;
    return false;
  }
  if (!reuse_pattern_) record_pattern();
  sparse_.off_identity_row_sums(row_sums_);
  coupling_ = row_sums_.maxCoeff();
  factored_ = false;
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

bool StepMatrix::solve_direct() {
  method_ = "sparse LU";
  if (!factored_) {
    if (sparse_.to_compressed(compressed_)) sparse_lu_ready_ = false;
    if (!sparse_lu_ready_) {
      sparse_lu_.analyzePattern(compressed_);
      sparse_lu_ready_ = true;
    }
    sparse_lu_.factorize(compressed_);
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

#include <odeval/problems/stiffness_spectrum.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

namespace {

using Triplet = Eigen::Triplet<Real, Index>;
using SparseMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, Index>;
using DenseMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

// Collects the entries of A = M^{-1/2} K M^{-1/2}, K = -df/dx, on the free
// degrees of freedom (3 per free particle, numbered in particle order).
// Blocks for one (row, col) pair may arrive several times: triplets are summed
// when the matrix is assembled.
class ScaledStiffnessSink final : public JacobianSink {
 public:
  explicit ScaledStiffnessSink(const ParticleSystem& system) : system_(system), free_index_(system.size(), -1) {
    for (Index i = 0; i < system.size(); ++i) {
      if (!system.pinned(i)) free_index_[static_cast<std::size_t>(i)] = free_count_++;
    }
  }

  void add_position_block(Index row, Index col, const Mat3& dfdx) override {
    const Index r = free_index_[static_cast<std::size_t>(row)];
    const Index c = free_index_[static_cast<std::size_t>(col)];
    // A pinned particle does not move: its rows and columns leave the problem.
    if (r < 0 || c < 0) return;
    const Real scale = -1 / std::sqrt(system_.masses()[row] * system_.masses()[col]);  // K = -df/dx
    for (Index a = 0; a < 3; ++a) {
      for (Index b = 0; b < 3; ++b) {
        if (dfdx(a, b) != 0) triplets_.emplace_back(3 * r + a, 3 * c + b, scale * dfdx(a, b));
      }
    }
  }
  void add_velocity_block(Index /*row*/, Index /*col*/, const Mat3& /*dfdv*/) override {}

  [[nodiscard]] Index dofs() const { return 3 * free_count_; }

  // The symmetric part (A + A^T) / 2: see the header on damping.
  [[nodiscard]] DenseMatrix dense() const {
    DenseMatrix a = DenseMatrix::Zero(dofs(), dofs());
    for (const Triplet& e : triplets_) a(e.row(), e.col()) += e.value();
    return (a + a.transpose()) / 2;
  }
  [[nodiscard]] SparseMatrix sparse() const {
    SparseMatrix a(dofs(), dofs());
    a.setFromTriplets(triplets_.begin(), triplets_.end());
    const SparseMatrix at = a.transpose();
    return (a + at) * Real{0.5};
  }

 private:
  const ParticleSystem& system_;
  std::vector<Index> free_index_;
  Index free_count_ = 0;
  std::vector<Triplet> triplets_;
};

Real frequency_of(Real eigenvalue) { return eigenvalue > 0 ? std::sqrt(eigenvalue) : Real{0}; }

// A fixed pseudo-random start vector: reproducible on every platform
// (mt19937_64's sequence is fixed by the standard; the distributions are
// not, hence the explicit scaling), and with probability one not orthogonal
// to the dominant eigenvector, which a structured vector (all ones) can be
// on a symmetric mesh.
VectorX start_vector(Index n) {
  std::mt19937_64 bits(20240601);
  VectorX q(n);
  for (Index i = 0; i < n; ++i) q[i] = static_cast<Real>(bits() >> 11) * 0x1p-53 - Real{0.5};
  return q.normalized();
}

// The largest eigenvalue of the symmetric `a` by the Lanczos iteration
// without reorthogonalisation: three vectors in memory, whatever the size.
// Lost orthogonality only duplicates converged Ritz values (Paige), so the
// largest Ritz value still converges to lambda_max from below; it is
// accepted when the residual bound |beta_j y_j| of its Ritz pair is below
// `tolerance` times it.
Real lanczos_largest(const SparseMatrix& a, Real tolerance) {
  const Index n = a.rows();
  const Index max_iterations = std::min<Index>(n, 5000);
  VectorX q = start_vector(n), q_prev = VectorX::Zero(n), w(n);
  VectorX alpha(max_iterations), beta(max_iterations);
  Real beta_prev = 0;
  Eigen::SelfAdjointEigenSolver<DenseMatrix> tridiagonal;
  for (Index j = 0; j < max_iterations; ++j) {
    w.noalias() = a * q;
    alpha[j] = q.dot(w);
    w -= alpha[j] * q + beta_prev * q_prev;
    beta[j] = w.norm();
    const Index m = j + 1;
    // The tridiagonal solve costs O(m^2): do it every few steps only.
    if (m % 8 == 0 || beta[j] == 0 || m == max_iterations) {
      tridiagonal.computeFromTridiagonal(alpha.head(m), beta.head(m - 1), Eigen::ComputeEigenvectors);
      const Real theta = tridiagonal.eigenvalues()[m - 1];
      const Real residual = std::abs(beta[j] * tridiagonal.eigenvectors()(m - 1, m - 1));
      // beta_j = 0: the Krylov space is invariant and theta is exact.
      if (residual <= tolerance * std::abs(theta) || beta[j] == 0 || m == n) return theta;
    }
    if (beta[j] == 0) break;
    q_prev = q;
    q = w / beta[j];
    beta_prev = beta[j];
  }
  throw std::runtime_error("largest_frequency: Lanczos did not converge in " + std::to_string(max_iterations) +
                           " iterations (" + std::to_string(n) + " degrees of freedom)");
}

}  // namespace

Real largest_frequency(const ParticleSystem& system, const State& state, Real t, SpectrumMethod method) {
  ScaledStiffnessSink sink(system);
  system.add_jacobian(t, state, sink);
  if (sink.dofs() == 0) return 0;
  const bool dense =
      method == SpectrumMethod::dense || (method == SpectrumMethod::automatic && sink.dofs() <= kDenseSpectrumLimit);
  if (dense) {
    const Eigen::SelfAdjointEigenSolver<DenseMatrix> solver(sink.dense(), Eigen::EigenvaluesOnly);
    return frequency_of(solver.eigenvalues().maxCoeff());
  }
  return frequency_of(lanczos_largest(sink.sparse(), 1e-12));
}

VectorX linearised_frequencies(const ParticleSystem& system, const State& state, Real t) {
  ScaledStiffnessSink sink(system);
  system.add_jacobian(t, state, sink);
  if (sink.dofs() == 0) return {};
  const Eigen::SelfAdjointEigenSolver<DenseMatrix> solver(sink.dense(), Eigen::EigenvaluesOnly);
  return solver.eigenvalues().unaryExpr(&frequency_of);
}

}  // namespace odeval

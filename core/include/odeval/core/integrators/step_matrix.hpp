#pragma once
// The linear algebra of the implicit steps.
//
// Every implicit step here solves for the velocity change dv of one step,
// and its Newton matrix has the form
//     J = I - W (cv D + cx K),   K = df/dx, D = df/dv,  W = M^-1
// (rows of pinned particles, whose inverse mass is 0, are the identity, so
// their dv stays 0). J is not symmetric in general: W scales rows by
// different masses and the damping part of a spring's df/dx is not
// symmetric. Under compression the elastic part of K has positive
// eigenvalues and the exact J can be indefinite. So every solver here either
// needs neither symmetry nor definiteness or checks its result:
//   - dense partial-pivoting LU for small systems (N-body: K is dense);
//   - for large sparse systems (spring networks) BiCGSTAB with a diagonal
//     preconditioner (written here on member work vectors, so that a solve
//     allocates nothing) while the step couples the velocities weakly (J close
//     to I, h w up to about 3: a few iterations), a direct factorisation
//     beyond, or once BiCGSTAB has failed on the matrix. It is factored once
//     per assembly and reused by every solve with it: the simplified Newton
//     iteration and its line search solve many times with one matrix.
// The direct factorisation is a sparse LDL^T where it can be (next
// paragraph), a sparse LU (partial pivoting) where not. With the definite
// part of the Jacobian, a spring network's K and D are symmetric and
// negative semidefinite (as drag's D), so M J restricted to the free
// particles, M - cv D - cx K, is symmetric positive definite: a Cholesky-type
// factorisation without pivoting applies, and costs a third or a quarter of
// the LU (measured on cloth-like 12 x 12 and 16 x 16 matrices: 0.9 against
// 3.1 ms, 2.6 against 9.2 ms; linearised backward Euler on the stiff cloth
// at the frame time, 4 s of motion: 0.15-0.18 s against 0.47-0.68 s). Each
// such solve is checked against J itself (its normwise backward error), so
// a force whose Jacobian is not symmetric, or a matrix on which LDL^T is
// inaccurate, falls back to the LU: the result is always a backward-stable
// solve of J.
// By default the implicit steps build J from the definite part of the force
// Jacobian (use_definite_part), as cloth codes do; the exact one is an option.
// Either way the residual is exact, so a converged Newton iteration is the
// step's exact solution.
//
// Assembly reuses the sparsity pattern: the forces emit their blocks in the
// same order at every evaluation, so after the first assembly each block's
// place in the block matrix (block_sparse_matrix.hpp) is known and later
// assemblies add the values in place instead of sorting coordinates again (a
// changed block sequence is detected and rebuilds the pattern).

#include <odeval/core/integrator.hpp>
#include <odeval/core/integrators/block_sparse_matrix.hpp>
#include <odeval/core/particle_system.hpp>
#include <odeval/core/sampled_timer.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <string>
#include <utility>
#include <vector>

namespace odeval {

class StepMatrix {
 public:
  // Dense LU for systems up to kDenseLimit particles whose Jacobian is
  // dense anyway (N-body: a block per pair) or that are tiny; sparse solvers
  // for the rest (a 50-particle rope is a tridiagonal band: dense LU of its
  // 150 x 150 matrix costs ten times its BiCGSTAB solve).
  static constexpr Index kDenseLimit = 100;
  static constexpr Index kTinyLimit = 8;
  // Above this coupling (about (h w)^2, see coupling()) a sparse matrix is
  // factored directly: BiCGSTAB's iterations grow as h w, and past h w ~ 3
  // they cost more than the factorisation on a 16 x 16 cloth (measured: the
  // implicit methods' stability bisection and the stiff cloth's ladder ran
  // 10 to 30% faster than with a limit of 100, where BiCGSTAB took up to its
  // 50 iterations before falling back).
  static constexpr Real kIterativeCouplingLimit = 10;

  // Use the definite part of the force Jacobian (JacobianSink::definite_part).
  void use_definite_part(bool definite) { definite_ = definite; }

  // Evaluates J at (t, s) for the coefficients cv, cx of the step.
  // The caller provides the Jacobian evaluation (so that it is counted):
  // `evaluate(sink)` must call system.add_jacobian(t, s, sink).
  // With `u` and `wku`, the same pass also computes wku = W K u (Baraff and
  // Witkin's h^2 K v0 term), sparing a second pass over the Jacobian.
  template <class Evaluate>
  void assemble(const ParticleSystem& system, Real cv, Real cx, Evaluate&& evaluate, const Matrix3X* u = nullptr,
                Matrix3X* wku = nullptr) {
    u_ = u;
    wku_ = wku;
    assembly_timer_.run([&] {
      if (wku_) wku_->setZero(3, system.size());
      begin(system, cv, cx);
      evaluate(static_cast<JacobianSink&>(sink_));
      if (!finish()) {  // the forces' blocks changed: once more, from scratch
        if (wku_) wku_->setZero();
        begin(system, cv, cx);
        evaluate(static_cast<JacobianSink&>(sink_));
        (void)finish();
      }
    });
    // A dense matrix is factored at once (its solves reuse the LU); a sparse
    // one at its first direct solve.
    if (dense_) {
      (void)factor([&] {
        dense_lu_.compute(dense_matrix_);
        return true;
      });
    }
  }

  // Solves J y = r on the 3 x N layout to within `accuracy` in y (2-norm;
  // the iterative solver stops there: Newton needs its update only to the
  // accuracy it will be judged by, and a good iterate has a small r).
  // Returns false, with why() saying so, when J is singular (or its solve
  // produced non-finite values).
  [[nodiscard]] bool solve(ConstPoints r, Points y, Real accuracy = 0);
  [[nodiscard]] const std::string& why() const { return why_; }

  // max_i sum_j |(J - I)_ij| of the last assembly: how strongly the step
  // couples the velocities (about (h w)^2 + h c for a spring network).
  [[nodiscard]] Real coupling() const { return coupling_; }

  // The largest normwise backward error |J y - r| / (|J| |y| + |r|) (max
  // norms) accepted from a sparse LDL^T solve, before falling back to the
  // LU. A backward-stable solve of a well-scaled system is at a few eps; an
  // LDL^T of a matrix that is not symmetric is off by the asymmetry.
  static constexpr Real kSymmetricBackwardError = 1e-13;

  // "dense LU", "BiCGSTAB", "sparse LDLT", "sparse LU": what the last solve
  // used.
  [[nodiscard]] const char* method() const { return method_; }

  // Factorisations and solves since construction, and the typical seconds
  // of one of them and of one assembly (with its Jacobian evaluation): the
  // implicit steps' cost beside their force evaluations. The force fields
  // and jacobian_evaluations are left to the caller, which counts them.
  [[nodiscard]] LinearAlgebraWork work() const {
    LinearAlgebraWork w = work_;
    w.jacobian_seconds = assembly_timer_.typical();
    w.factorisation_seconds = factorisation_timer_.typical();
    w.solve_seconds = solve_timer_.typical();
    return w;
  }

 private:
  // The linear algebra's counts; the typical times of one assembly, one
  // factorisation and one solve (work()).
  LinearAlgebraWork work_;
  SampledTimer assembly_timer_;
  SampledTimer factorisation_timer_;
  SampledTimer solve_timer_;
  // Times and counts one factorisation: returns f().
  template <class F>
  bool factor(F&& f) {
    ++work_.factorisations;
    return factorisation_timer_.run(f);
  }

  class Sink final : public JacobianSink {
   public:
    StepMatrix* owner = nullptr;
    void add_position_block(Index row, Index col, const Mat3& dfdx) override {
      owner->add(row, col, owner->cx_, dfdx);
      if (owner->wku_) owner->wku_->col(row) += owner->inverse_mass_[row] * (dfdx * owner->u_->col(col));
    }
    void add_velocity_block(Index row, Index col, const Mat3& dfdv) override { owner->add(row, col, owner->cv_, dfdv); }
    void add_blocks(Index row, Index col, const Mat3& dfdx, const Mat3& dfdv) override {
      owner->add(row, col, 1, owner->cx_ * dfdx + owner->cv_ * dfdv);
      if (owner->wku_) owner->wku_->col(row) += owner->inverse_mass_[row] * (dfdx * owner->u_->col(col));
    }
    void add_pair_blocks(Index i, Index j, const Mat3& dfdx, const Mat3* dfdv) override {
      const Mat3 b = dfdv ? Mat3(owner->cx_ * dfdx + owner->cv_ * *dfdv) : Mat3(owner->cx_ * dfdx);
      owner->add(i, j, 1, b);
      owner->add(i, i, -1, b);
      owner->add(j, i, 1, b);
      owner->add(j, j, -1, b);
      if (owner->wku_) {
        const Vec3 ku = dfdx * (owner->u_->col(j) - owner->u_->col(i));
        owner->wku_->col(i) += owner->inverse_mass_[i] * ku;
        owner->wku_->col(j) -= owner->inverse_mass_[j] * ku;
      }
    }
    [[nodiscard]] bool definite_part() const override { return owner->definite_; }
  };

  void begin(const ParticleSystem& system, Real cv, Real cx);
  void add(Index row, Index col, Real c, const Mat3& block);
  [[nodiscard]] bool finish();  // false: assemble again

  using Sparse = Eigen::SparseMatrix<Real>;
  // Where the k-th block of an assembly goes: checked against the recorded
  // coordinates, so that a changed block sequence is detected.
  struct BlockSlot {
    Index row;
    Index col;
    Index block;
  };
  bool reuse_pattern_ = false;   // the slots are valid for the next assembly
  bool pattern_broken_ = false;  // this assembly's blocks differ from the recorded ones
  std::vector<BlockSlot> slots_;
  std::size_t next_block_ = 0;
  // The first assembly (or one after a changed sequence) collects its
  // blocks here, and finish() builds the pattern from them.
  std::vector<std::pair<Index, Index>> new_coords_;
  std::vector<Mat3> new_blocks_;
  std::vector<Index> new_slots_;
  void record_pattern();
  Index n_ = 0;  // particles
  bool definite_ = false;
  Real coupling_ = 0;
  const Matrix3X* u_ = nullptr;
  Matrix3X* wku_ = nullptr;
  bool dense_ = true;
  Real cv_ = 0;
  Real cx_ = 0;
  VectorX inverse_mass_;
  Sink sink_;
  Eigen::MatrixXd dense_matrix_;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu_;
  BlockSparseMatrix sparse_;
  Sparse compressed_;  // sparse_ in compressed-column form, for the sparse LU
  // BiCGSTAB with a diagonal (Jacobi) preconditioner on member work vectors:
  // Eigen's allocates about ten vectors per solve, and the step loop must
  // not allocate.
  [[nodiscard]] bool solve_iterative(Real tolerance, int max_iterations);
  VectorX inverse_diagonal_;
  VectorX row_sums_;  // of |J - I|, for coupling()
  VectorX r_, r0_, p_, v_, s_, t_, y_, z_;
  Eigen::SparseLU<Sparse> sparse_lu_;
  bool sparse_lu_ready_ = false;  // the pattern is analysed
  bool direct_ = false;           // this assembly is solved by a factorisation
  // Which factors of this assembly are held: none yet, the LDL^T's, or the LU's.
  enum class Factors { none, symmetric, lu };
  Factors factors_ = Factors::none;
  [[nodiscard]] bool solve_direct();
  [[nodiscard]] bool factor_direct();  // this assembly's sparse factors
  [[nodiscard]] bool solve_untimed(ConstPoints r, Points y, Real accuracy);
  [[nodiscard]] bool factor_lu();
  // M J on the free particles (the identity on the pinned ones), the
  // pattern of compressed_; rows scaled by the masses, the columns of pinned
  // particles moved to the right-hand side.
  Sparse symmetric_;
  Eigen::SimplicialLDLT<Sparse> symmetric_ldlt_;
  bool symmetric_ready_ = false;  // the pattern is analysed
  [[nodiscard]] bool factor_symmetric();
  [[nodiscard]] bool solve_symmetric();
  VectorX symmetric_rhs_;
  VectorX check_;  // J y, for the backward error
  VectorX rhs_;
  VectorX solution_;
  std::string why_;
  const char* method_ = "dense LU";
};

}  // namespace odeval

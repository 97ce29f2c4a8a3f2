// CVODE references (SUNDIALS 6, SUNContext API):
//   cvode-adams: variable-order Adams-Moulton (orders 1-12) with fixed-point
//                iteration (SUNNonlinSol_FixedPoint, no Anderson acceleration),
//                for non-stiff problems such as orbits;
//   cvode-bdf:   variable-order BDF (orders 1-5) with Newton iteration and the
//                analytic Jacobian, solved with a dense LU (up to 100 particles
//                by default), sparse KLU, or matrix-free SPGMR (no
//                preconditioner, analytic Jacobian-vector products), for stiff
//                springs.
// Tolerances: scalar rtol and the per-component atol vector (CVodeSVtolerances):
// atol * L on positions, atol * V on velocities. The state is integrated in
// place in a State buffer that CVODE sees through an N_Vector over it (no
// copies): odeval's contiguous vector by default (odeval/sundials/
// contiguous_vector.hpp: the same roundings, compiled optimised), or
// SUNDIALS' serial vector (N_VMake_Serial) with options.vector =
// "sundials-serial". Every combination of method and linear solver works with
// both.
// Every SUNDIALS object is owned by a unique_ptr with its deleter; every flag
// is checked and a failure becomes a ReferenceFailure naming the flag
// (CVodeGetReturnFlagName) and the time reached (CVodeGetCurrentTime).

#include <odeval/reference/reference.hpp>

#include <odeval/core/jacobian_product.hpp>

#include "common.hpp"
#include "defaults.hpp"
#include "factories.hpp"
#include "jacobian.hpp"
#include "timed_linear_solver.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <odeval/sundials/contiguous_vector.hpp>
#include <odeval/sundials/handles.hpp>

#include <Eigen/SparseCore>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

static_assert(std::is_same_v<realtype, odeval::Real>, "SUNDIALS is built for another real type than odeval::Real");

namespace odeval {

namespace {

enum class Method { adams, bdf };
enum class LinearSolver { none, dense, klu, spgmr };

// Resolved settings of one CVODE reference (defaults applied, validated).
struct CvodeSettings {
  Method method = Method::adams;
  Real rtol = 0;
  Real atol = 0;
  long max_steps = 0;
  int max_order = 0;          // 0: CVODE's maximum (12 Adams, 5 BDF)
  std::string linear_solver;  // as requested; empty: by system size
  sundials::VectorKind vector = sundials::VectorKind::odeval;
  ReferenceOptions options;  // the scales
};

struct FreeDeleter {
  void operator()(char* p) const noexcept { std::free(p); }
};

using sundials::ContextPtr;
using sundials::CvodeMemoryPtr;
using sundials::LinearSolverPtr;
using sundials::MatrixPtr;
using sundials::NonlinearSolverPtr;
using sundials::VectorKind;
using sundials::VectorPtr;

using SparseJacobian = Eigen::SparseMatrix<Real, Eigen::ColMajor, sunindextype>;

// CVODE's names for its flags; the returned strings are malloc'ed by SUNDIALS.
std::string flag_name(int flag, char* (*namer)(long int)) {
  const std::unique_ptr<char, FreeDeleter> name(namer(flag));
  return name ? std::string(name.get()) : "flag " + std::to_string(flag);
}

// One CVODE integration from (t0, initial). Not copyable or movable: CVODE
// keeps `this` as its user data, and the N_Vector wraps `y_`'s buffer.
// Members are declared in creation order, so they are destroyed in reverse:
// the CVODE memory first, the context last, the wrapped State after all.
class CvodeIntegration {
 public:
  CvodeIntegration(const ParticleSystem& system, const CvodeSettings& settings, const State& initial, Real t0);
  CvodeIntegration(const CvodeIntegration&) = delete;
  CvodeIntegration& operator=(const CvodeIntegration&) = delete;
  ~CvodeIntegration() = default;

  [[nodiscard]] ReferenceSolution solve(std::span<const Real> times);

 private:
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user);
  static int dense_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector);
  static int sparse_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector,
                             N_Vector);
  static int jacobian_times(N_Vector v, N_Vector Jv, realtype t, N_Vector y, N_Vector fy, void* user, N_Vector);
  static void error_handler(int code, const char* module, const char* function, char* message, void* user);

  // Runs a callback body: an exception is recorded (to be rethrown once CVODE
  // has returned) and reported to CVODE as an unrecoverable failure (-1).
  template <class Body>
  int guarded(Body&& body) noexcept {
    try {
      body();
      return 0;
    } catch (...) {
      if (!callback_error_) callback_error_ = std::current_exception();
      return -1;
    }
  }

  void check(int flag, const char* call);     // CVODE main-module return flags (< 0: failure)
  void check_ls(int flag, const char* call);  // CVLS linear-solver interface flags
  template <class T>
  T* require(T* handle, const char* call);  // a constructor's NULL is a memory failure
  [[noreturn]] void fail(const std::string& flag, const std::string& call);

  void load(N_Vector y);  // copies y into scratch_ (add_jacobian reads a State)
  void assemble_sparse(Real t, const State& s);
  void fill_sparse_jacobian(Real t, N_Vector y, SUNMatrix J);
  void setup_linear_solver();
  [[nodiscard]] std::string describe() const;

  const ParticleSystem& system_;
  CvodeSettings settings_;
  Index n_;
  Real t0_;
  LinearSolver solver_ = LinearSolver::none;
  State y_;        // the solution, integrated in place (wrapped by y_vector_)
  State scratch_;  // the state at which a Jacobian is evaluated
  std::vector<Eigen::Triplet<Real, sunindextype>> triplets_;
  SparseJacobian sparse_;
  long jacobian_storage_ = 0;
  std::exception_ptr callback_error_;
  std::string last_message_;

  ContextPtr context_;
  VectorPtr y_vector_;
  VectorPtr abstol_;
  // With odeval's vector: a serial vector over y_'s buffer for the dense and
  // KLU solvers' constructors, which accept serial vectors only and read no
  // more than their ID and length (contiguous_vector.hpp); CVODE never sees it.
  VectorPtr serial_template_;
  MatrixPtr matrix_;
  LinearSolverPtr linear_solver_;
  // BDF: the solver CVODE sees, linear_solver_ with its setups and solves
  // timed; and the times of the force and Jacobian evaluations, the unit and
  // the other part of the cost (SolverStatistics).
  detail::LinearSolverTimes linear_solver_times_;
  LinearSolverPtr timed_solver_;
  SampledTimer rhs_timer_;
  SampledTimer jacobian_timer_;
  NonlinearSolverPtr nonlinear_solver_;
  CvodeMemoryPtr memory_;
};

const char* method_name(Method m) { return m == Method::adams ? "cvode-adams" : "cvode-bdf"; }

CvodeIntegration::CvodeIntegration(const ParticleSystem& system, const CvodeSettings& settings, const State& initial,
                                   Real t0)
    : system_(system), settings_(settings), n_(system.size()), t0_(t0), y_(initial), scratch_(initial) {
  system_.hold_pinned(y_);  // a pinned particle never moves (core convention)
  const auto dim = static_cast<sunindextype>(6 * n_);

  SUNContext context = nullptr;
  const int context_flag = SUNContext_Create(nullptr, &context);
  context_.reset(context);
  if (context_flag != 0 || !context_) fail("CV_MEM_FAIL", "SUNContext_Create");

  // Zero copy: CVODE integrates directly in y_'s buffer. The tolerance
  // vector is of the same kind (CVODE copies it with y's operations).
  const VectorKind kind = settings_.vector;
  const char* maker = kind == VectorKind::odeval ? "make_contiguous_vector" : "N_VMake_Serial";
  y_vector_ = sundials::make_vector(kind, dim, y_.data().data(), context_.get());
  require(y_vector_.get(), maker);
  abstol_ = sundials::make_owned_vector(kind, dim, context_.get());
  require(abstol_.get(), maker);
  const std::vector<Real> atol = detail::absolute_tolerance_vector(n_, settings_.atol, settings_.options);
  std::copy(atol.begin(), atol.end(), N_VGetArrayPointer(abstol_.get()));

  memory_.reset(
      require(CVodeCreate(settings_.method == Method::adams ? CV_ADAMS : CV_BDF, context_.get()), "CVodeCreate"));
  check(CVodeSetErrHandlerFn(memory_.get(), error_handler, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(memory_.get(), rhs, t0_, y_vector_.get()), "CVodeInit");
  check(CVodeSVtolerances(memory_.get(), settings_.rtol, abstol_.get()), "CVodeSVtolerances");
  check(CVodeSetUserData(memory_.get(), this), "CVodeSetUserData");
  check(CVodeSetMaxNumSteps(memory_.get(), settings_.max_steps), "CVodeSetMaxNumSteps");
  if (settings_.max_order > 0) check(CVodeSetMaxOrd(memory_.get(), settings_.max_order), "CVodeSetMaxOrd");

  if (settings_.method == Method::adams) {
    // m = 0: plain fixed-point iteration, no Anderson acceleration.
    nonlinear_solver_.reset(
        require(SUNNonlinSol_FixedPoint(y_vector_.get(), 0, context_.get()), "SUNNonlinSol_FixedPoint"));
    check(CVodeSetNonlinearSolver(memory_.get(), nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
  } else {
    nonlinear_solver_.reset(require(SUNNonlinSol_Newton(y_vector_.get(), context_.get()), "SUNNonlinSol_Newton"));
    check(CVodeSetNonlinearSolver(memory_.get(), nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
    setup_linear_solver();
  }
}

void CvodeIntegration::setup_linear_solver() {
  const std::string& requested = settings_.linear_solver;
  if (requested.empty()) {
    solver_ = n_ <= defaults::kDenseMaxParticles ? LinearSolver::dense : LinearSolver::klu;
  } else if (requested == "dense") {
    solver_ = LinearSolver::dense;
  } else if (requested == "klu") {
    solver_ = LinearSolver::klu;
  } else {
    solver_ = LinearSolver::spgmr;  // validated by the factory
  }
  const auto dim = static_cast<sunindextype>(6 * n_);
  N_Vector matrix_template = y_vector_.get();
  if (solver_ != LinearSolver::spgmr && settings_.vector != VectorKind::serial) {
    serial_template_.reset(require(N_VMake_Serial(dim, y_.data().data(), context_.get()), "N_VMake_Serial"));
    matrix_template = serial_template_.get();
  }
  const auto timed = [this] {
    timed_solver_.reset(
        require(detail::make_timed_linear_solver(linear_solver_.get(), &linear_solver_times_, context_.get()),
                "make_timed_linear_solver"));
    return timed_solver_.get();
  };
  switch (solver_) {
    case LinearSolver::dense:
      matrix_.reset(require(SUNDenseMatrix(dim, dim, context_.get()), "SUNDenseMatrix"));
      linear_solver_.reset(require(SUNLinSol_Dense(matrix_template, matrix_.get(), context_.get()), "SUNLinSol_Dense"));
      check_ls(CVodeSetLinearSolver(memory_.get(), timed(), matrix_.get()), "CVodeSetLinearSolver");
      check_ls(CVodeSetJacFn(memory_.get(), dense_jacobian), "CVodeSetJacFn");
      jacobian_storage_ = static_cast<long>(dim) * static_cast<long>(dim);
      break;
    case LinearSolver::klu: {
      // The pattern is the system's (pinned rows are left out whatever the
      // state), so it is sized once from the Jacobian at t0.
      assemble_sparse(t0_, y_);
      const sunindextype nnz = std::max<sunindextype>(sparse_.nonZeros(), 1);
      matrix_.reset(require(SUNSparseMatrix(dim, dim, nnz, CSC_MAT, context_.get()), "SUNSparseMatrix"));
      // Store the pattern now, so that KLU's first symbolic analysis is also
      // its last (sparse_jacobian refills only the values when it is unchanged).
      std::copy(sparse_.outerIndexPtr(), sparse_.outerIndexPtr() + dim + 1, SM_INDEXPTRS_S(matrix_.get()));
      std::copy(sparse_.innerIndexPtr(), sparse_.innerIndexPtr() + sparse_.nonZeros(), SM_INDEXVALS_S(matrix_.get()));
      linear_solver_.reset(require(SUNLinSol_KLU(matrix_template, matrix_.get(), context_.get()), "SUNLinSol_KLU"));
      // AMD on the symmetrized pattern: the blocks of a spring network are
      // structurally symmetric, and AMD fills in less than KLU's default COLAMD.
      if (SUNLinSol_KLUSetOrdering(linear_solver_.get(), 0) != SUNLS_SUCCESS) {
        fail("SUNLS_ILL_INPUT", "SUNLinSol_KLUSetOrdering");
      }
      check_ls(CVodeSetLinearSolver(memory_.get(), timed(), matrix_.get()), "CVodeSetLinearSolver");
      check_ls(CVodeSetJacFn(memory_.get(), sparse_jacobian), "CVodeSetJacFn");
      jacobian_storage_ = static_cast<long>(nnz);
      break;
    }
    case LinearSolver::spgmr:
      // maxl = 0: SPGMR's default Krylov dimension (5).
      linear_solver_.reset(
          require(SUNLinSol_SPGMR(y_vector_.get(), SUN_PREC_NONE, 0, context_.get()), "SUNLinSol_SPGMR"));
      check_ls(CVodeSetLinearSolver(memory_.get(), timed(), nullptr), "CVodeSetLinearSolver");
      check_ls(CVodeSetJacTimes(memory_.get(), nullptr, jacobian_times), "CVodeSetJacTimes");
      jacobian_storage_ = 0;
      break;
    case LinearSolver::none:
      break;
  }
}

ReferenceSolution CvodeIntegration::solve(std::span<const Real> times) {
  ReferenceSolution out;
  out.times.assign(times.begin(), times.end());
  out.states.reserve(times.size());
  for (const Real t : times) {
    if (t != t0_) {  // only the first output may be t0: the initial state
      Real reached = t0_;
      check(CVode(memory_.get(), t, y_vector_.get(), &reached, CV_NORMAL), "CVode");
    }
    out.states.push_back(y_);
  }

  void* mem = memory_.get();
  SolverStatistics& st = out.statistics;
  long rhs_evaluations = 0;
  check(CVodeGetNumSteps(mem, &st.steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(mem, &rhs_evaluations), "CVodeGetNumRhsEvals");
  check(CVodeGetNumErrTestFails(mem, &st.error_test_failures), "CVodeGetNumErrTestFails");
  check(CVodeGetNumNonlinSolvIters(mem, &st.nonlinear_iterations), "CVodeGetNumNonlinSolvIters");
  check(CVodeGetNumNonlinSolvConvFails(mem, &st.nonlinear_failures), "CVodeGetNumNonlinSolvConvFails");
  check(CVodeGetNumLinSolvSetups(mem, &st.linear_setups), "CVodeGetNumLinSolvSetups");
  if (solver_ != LinearSolver::none) {
    long ls_rhs = 0;  // difference-quotient evaluations: none with the analytic Jacobian
    check_ls(CVodeGetNumJacEvals(mem, &st.jacobian_evaluations), "CVodeGetNumJacEvals");
    check_ls(CVodeGetNumLinRhsEvals(mem, &ls_rhs), "CVodeGetNumLinRhsEvals");
    check_ls(CVodeGetNumLinIters(mem, &st.linear_iterations), "CVodeGetNumLinIters");
    check_ls(CVodeGetNumJtimesEvals(mem, &st.jacobian_vector_products), "CVodeGetNumJtimesEvals");
    rhs_evaluations += ls_rhs;
  }
  st.rhs_evaluations = rhs_evaluations;
  st.jacobian_storage = jacobian_storage_;
  if (solver_ != LinearSolver::none) {
    // One solve per Newton iteration (counted by the wrapper, so whatever
    // the solver); the times are measured in this solve.
    st.linear_solves = static_cast<long>(linear_solver_times_.solves.calls());
    st.rhs_evaluation_seconds = rhs_timer_.typical();
    st.jacobian_evaluation_seconds = jacobian_timer_.typical();
    st.linear_setup_seconds = linear_solver_times_.setups.typical();
    st.linear_solve_seconds = linear_solver_times_.solves.typical();
  }
  out.relative_tolerance = settings_.rtol;
  out.absolute_tolerance = settings_.atol;
  out.settings = describe();
  return out;
}

std::string CvodeIntegration::describe() const {
  std::string s = "CVODE " SUNDIALS_VERSION " ";
  if (settings_.method == Method::adams) {
    s += "Adams-Moulton, fixed-point iteration";
  } else {
    s += "BDF, Newton with ";
    switch (solver_) {
      case LinearSolver::dense:
        s += "dense LU (analytic Jacobian)";
        break;
      case LinearSolver::klu:
        s += "sparse KLU (analytic Jacobian, " + std::to_string(jacobian_storage_) + " nonzeros)";
        break;
      case LinearSolver::spgmr:
        s += "matrix-free SPGMR (analytic J v, no preconditioner)";
        break;
      case LinearSolver::none:
        break;
    }
  }
  s += settings_.vector == VectorKind::odeval ? ", odeval N_Vector" : ", SUNDIALS serial N_Vector";
  const int max_order = settings_.max_order > 0 ? settings_.max_order : (settings_.method == Method::adams ? 12 : 5);
  s += ", max order " + std::to_string(max_order);
  s += detail::tolerance_text(settings_.rtol, settings_.atol, settings_.options, settings_.max_steps);
  return s;
}

// --- callbacks ---

int CvodeIntegration::rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto& self = *static_cast<CvodeIntegration*>(user);
  return self.guarded([&] {
    // A stop request ends the solve here, through the callback's failure
    // path: CVODE returns CV_RHSFUNC_FAIL and fail() rethrows this.
    if (self.settings_.options.stop.stop_requested()) throw Interrupted();
    const Index n = self.n_;
    const Real* in = N_VGetArrayPointer(y);
    Real* out = N_VGetArrayPointer(ydot);
    const ConstPointsMap x(in, 3, n);
    const ConstPointsMap v(in + 3 * n, 3, n);
    PointsMap dx(out, 3, n);
    PointsMap dv(out + 3 * n, 3, n);
    dx = v;
    if (self.solver_ == LinearSolver::none) {
      self.system_.accelerations(t, x, v, dv);
      return;
    }
    self.rhs_timer_.run([&] { self.system_.accelerations(t, x, v, dv); });
  });
}

void CvodeIntegration::load(N_Vector y) {
  const Real* in = N_VGetArrayPointer(y);
  std::copy(in, in + 6 * n_, scratch_.data().data());
}

int CvodeIntegration::dense_jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector,
                                     N_Vector, N_Vector) {
  auto& self = *static_cast<CvodeIntegration*>(user);
  return self.guarded([&] {
    self.jacobian_timer_.run([&] {
      self.load(y);
      SUNMatZero(J);
      detail::for_each_jacobian_entry(self.system_, t, self.scratch_,
                                      [J](Index r, Index c, Real value) { SM_ELEMENT_D(J, r, c) += value; });
    });
  });
}

void CvodeIntegration::assemble_sparse(Real t, const State& s) {
  triplets_.clear();
  // An explicit (zero) diagonal: CVODE forms I - gamma J in place in the same
  // pattern (SUNMatScaleAddI), and a missing diagonal entry would make it
  // reallocate and copy the whole matrix at every linear-solver setup.
  for (Index r = 0; r < 6 * n_; ++r)
    triplets_.emplace_back(static_cast<sunindextype>(r), static_cast<sunindextype>(r), 0);
  detail::for_each_jacobian_entry(system_, t, s, [this](Index r, Index c, Real value) {
    triplets_.emplace_back(static_cast<sunindextype>(r), static_cast<sunindextype>(c), value);
  });
  const auto dim = static_cast<sunindextype>(6 * n_);
  sparse_.resize(dim, dim);
  sparse_.setFromTriplets(triplets_.begin(), triplets_.end());  // sums repeated entries
  sparse_.makeCompressed();
}

int CvodeIntegration::sparse_jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector,
                                      N_Vector, N_Vector) {
  auto& self = *static_cast<CvodeIntegration*>(user);
  return self.guarded([&] { self.jacobian_timer_.run([&] { self.fill_sparse_jacobian(t, y, J); }); });
}

void CvodeIntegration::fill_sparse_jacobian(Real t, N_Vector y, SUNMatrix J) {
  load(y);
  assemble_sparse(t, scratch_);
  const sunindextype nnz = sparse_.nonZeros();
  const sunindextype columns = sparse_.cols();
  const bool same_pattern =
      nnz <= SM_NNZ_S(J) &&
      std::equal(sparse_.outerIndexPtr(), sparse_.outerIndexPtr() + columns + 1, SM_INDEXPTRS_S(J)) &&
      std::equal(sparse_.innerIndexPtr(), sparse_.innerIndexPtr() + nnz, SM_INDEXVALS_S(J));
  if (!same_pattern) {
    // Only a force that emits blocks depending on the state gets here
    // (after the first call, whose pattern KLU has not seen yet either).
    if (nnz > SM_NNZ_S(J)) {
      if (SUNSparseMatrix_Reallocate(J, nnz) != 0) throw std::runtime_error("SUNSparseMatrix_Reallocate failed");
      jacobian_storage_ = std::max(jacobian_storage_, static_cast<long>(nnz));
    }
    std::copy(sparse_.outerIndexPtr(), sparse_.outerIndexPtr() + columns + 1, SM_INDEXPTRS_S(J));
    std::copy(sparse_.innerIndexPtr(), sparse_.innerIndexPtr() + nnz, SM_INDEXVALS_S(J));
    // A new pattern needs a new symbolic factorization.
    if (SUNLinSol_KLUReInit(linear_solver_.get(), J, SM_NNZ_S(J), SUNKLU_REINIT_PARTIAL) != 0) {
      throw std::runtime_error("SUNLinSol_KLUReInit failed");
    }
  }
  std::copy(sparse_.valuePtr(), sparse_.valuePtr() + nnz, SM_DATA_S(J));
}

int CvodeIntegration::jacobian_times(N_Vector v, N_Vector Jv, realtype t, N_Vector y, N_Vector /*fy*/, void* user,
                                     N_Vector) {
  auto& self = *static_cast<CvodeIntegration*>(user);
  return self.guarded([&] {
    const Index n = self.n_;
    self.load(y);
    const Real* in = N_VGetArrayPointer(v);
    Real* out = N_VGetArrayPointer(Jv);
    // Top half: d(x')/dv = I.
    std::copy(in + 3 * n, in + 6 * n, out);
    // Bottom half: M^-1 (dF/dx v_x + dF/dv v_v), matrix-free.
    acceleration_jacobian_product(self.system_, t, self.scratch_, ConstPointsMap(in, 3, n),
                                  ConstPointsMap(in + 3 * n, 3, n), PointsMap(out + 3 * n, 3, n));
  });
}

void CvodeIntegration::error_handler(int code, const char* /*module*/, const char* function, char* message,
                                     void* user) {
  // Replaces CVODE's printing to stderr: errors are kept for the exception's
  // text, warnings (code > 0) are dropped.
  if (code > 0) return;
  auto& self = *static_cast<CvodeIntegration*>(user);
  try {
    self.last_message_ = std::string(function ? function : "") + ": " + (message ? message : "");
  } catch (...) {  // never let an exception cross into C
  }
}

// --- flag checking ---

void CvodeIntegration::check(int flag, const char* call) {
  if (flag < 0) fail(flag_name(flag, CVodeGetReturnFlagName), call);
}

void CvodeIntegration::check_ls(int flag, const char* call) {
  if (flag != CVLS_SUCCESS) fail(flag_name(flag, CVodeGetLinReturnFlagName), call);
}

template <class T>
T* CvodeIntegration::require(T* handle, const char* call) {
  if (!handle) fail("CV_MEM_FAIL", std::string(call) + " returned NULL");
  return handle;
}

void CvodeIntegration::fail(const std::string& flag, const std::string& call) {
  if (callback_error_) {
    // A callback threw: its exception is the cause, CVODE's flag the symptom.
    std::exception_ptr error = callback_error_;
    callback_error_ = nullptr;
    std::rethrow_exception(error);
  }
  Real reached = t0_;
  if (memory_) CVodeGetCurrentTime(memory_.get(), &reached);
  // CVODE's message names the function that failed; when that is the call
  // itself ("CVode: CVode: At t = ..."), it is said once.
  std::string detail = call;
  if (!last_message_.empty()) {
    detail = last_message_.rfind(call + ": ", 0) == 0 ? last_message_ : call + ": " + last_message_;
  }
  throw ReferenceFailure(method_name(settings_.method), flag, reached, detail);
}

// --- the Reference ---

class CvodeReference final : public Reference {
 public:
  explicit CvodeReference(CvodeSettings settings) : settings_(std::move(settings)) {}

  [[nodiscard]] std::string name() const override { return method_name(settings_.method); }

  [[nodiscard]] ReferenceSolution solve(const ParticleSystem& system, const State& initial, Real t0,
                                        std::span<const Real> times) const override {
    detail::check_initial_state(system, initial);
    detail::check_output_times(t0, times);
    if (system.size() == 0) throw std::invalid_argument(name() + ": the system has no particles");
    CvodeIntegration integration(system, settings_, initial, t0);
    return integration.solve(times);
  }

 private:
  CvodeSettings settings_;
};

std::unique_ptr<Reference> make_cvode(Method method, const ReferenceOptions& options) {
  const char* who = method_name(method);
  detail::check_common_options(options, who);
  const int order_cap = method == Method::adams ? 12 : 5;
  if (options.max_order < 0 || options.max_order > order_cap) {
    throw std::invalid_argument(std::string(who) + ": max_order must be in [1, " + std::to_string(order_cap) +
                                "] (0: " + std::to_string(order_cap) + "), got " + std::to_string(options.max_order));
  }
  const std::string& ls = options.linear_solver;
  if (method == Method::bdf && !(ls.empty() || ls == "dense" || ls == "klu" || ls == "spgmr")) {
    throw std::invalid_argument(std::string(who) + ": linear solver '" + ls +
                                "' is not one of: dense, klu, spgmr (empty: by size)");
  }
  const std::optional<VectorKind> vector =
      options.vector.empty() ? VectorKind::odeval : sundials::parse_vector_kind(options.vector);
  if (!vector) {
    throw std::invalid_argument(std::string(who) + ": vector '" + options.vector +
                                "' is not one of: odeval, sundials-serial (empty: odeval)");
  }
  CvodeSettings s;
  s.method = method;
  s.vector = *vector;
  s.rtol = options.relative_tolerance > 0 ? options.relative_tolerance : defaults::kCvodeRelativeTolerance;
  s.atol = options.absolute_tolerance > 0 ? options.absolute_tolerance : defaults::kCvodeAbsoluteTolerance;
  s.max_steps = options.max_steps > 0 ? options.max_steps : defaults::kMaxStepsPerOutput;
  s.max_order = options.max_order;
  // Adams has no linear solver: the option is ignored there (one options
  // struct may serve every reference of a cross-check).
  s.linear_solver = method == Method::bdf ? ls : std::string();
  s.options = options;
  return std::make_unique<CvodeReference>(std::move(s));
}

}  // namespace

namespace detail {

std::unique_ptr<Reference> make_cvode_adams(const ReferenceOptions& options) {
  return make_cvode(Method::adams, options);
}

std::unique_ptr<Reference> make_cvode_bdf(const ReferenceOptions& options) { return make_cvode(Method::bdf, options); }

}  // namespace detail

}  // namespace odeval

// CVODE Adams-Moulton with fixed-point iteration (the project's cvode-adams
// reference settings, at rtol 1e-8) on the plain copy of the damped 64 x 64
// cloth, one internal step per iteration (CV_ONE_STEP), 400 steps from t = 0
// per repetition, on each N_Vector:
//   cvode/adams-serial/cloth64   SUNDIALS' serial vector (Debian's library)
//   cvode/adams-odeval/cloth64   odeval's contiguous vector (odeval::sundials)
// Its steps vary in size and in evaluations, so the figure to compare is
// particle_eval, the cost per right-hand-side evaluation: the evaluation
// itself plus CVODE's vector work per evaluation.

#include "measurement.hpp"
#include "plain_state.hpp"
#include "registration.hpp"

#include <odeval/sundials/contiguous_vector.hpp>
#include <odeval/sundials/handles.hpp>

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval::bench {

namespace {

constexpr double kRelativeTolerance = 1e-8;
constexpr double kAbsoluteTolerance = 1e-10;  // m and m/s: the cloth is 1 m across
constexpr double kFarTime = 1e6;              // CV_ONE_STEP never reaches it

using sundials::ContextPtr;
using sundials::CvodeMemoryPtr;
using sundials::NonlinearSolverPtr;
using sundials::VectorKind;
using sundials::VectorPtr;

struct RightHandSide {
  const PlainSpringSystem* plain;
  std::uint64_t evaluations = 0;
};

int cvode_derivative(realtype /*t*/, N_Vector y, N_Vector ydot, void* user) noexcept {
  auto& rhs = *static_cast<RightHandSide*>(user);
  ++rhs.evaluations;
  plain_derivative(*rhs.plain, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

// One CVODE Adams integration. Members in creation order, destroyed in
// reverse: the CVODE memory first, the context last. Not movable: CVODE
// keeps a pointer to rhs_.
class CvodeAdams {
 public:
  CvodeAdams(const PlainSpringSystem& plain, const std::vector<double>& y0, VectorKind kind) : rhs_{&plain}, y0_(y0) {
    SUNContext context = nullptr;
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
    context_.reset(context);
    const auto dim = static_cast<sunindextype>(y0_.size());
    y_ = sundials::make_owned_vector(kind, dim, context_.get());
    require(y_.get(), "make_owned_vector");
    load_initial();
    // m = 0: plain fixed-point iteration, no Anderson acceleration.
    solver_.reset(require(SUNNonlinSol_FixedPoint(y_.get(), 0, context_.get()), "SUNNonlinSol_FixedPoint"));
    memory_.reset(require(CVodeCreate(CV_ADAMS, context_.get()), "CVodeCreate"));
    check(CVodeInit(memory_.get(), cvode_derivative, 0, y_.get()), "CVodeInit");
    check(CVodeSStolerances(memory_.get(), kRelativeTolerance, kAbsoluteTolerance), "CVodeSStolerances");
    check(CVodeSetUserData(memory_.get(), &rhs_), "CVodeSetUserData");
    check(CVodeSetNonlinearSolver(memory_.get(), solver_.get()), "CVodeSetNonlinearSolver");
  }
  CvodeAdams(const CvodeAdams&) = delete;
  CvodeAdams& operator=(const CvodeAdams&) = delete;

  // One internal step; the CVODE return flag (< 0: failure).
  int step() {
    realtype reached = 0;
    return CVode(memory_.get(), kFarTime, y_.get(), &reached, CV_ONE_STEP);
  }
  [[nodiscard]] std::uint64_t evaluations() const { return rhs_.evaluations; }
  // The order of the last step: an Adams step of order q costs q (q + 1) / 2
  // vector updates of its Nordsieck history on top of its evaluations.
  [[nodiscard]] int last_order() const {
    int order = 0;
    check(CVodeGetLastOrder(memory_.get(), &order), "CVodeGetLastOrder");
    return order;
  }

 private:
  template <class T>
  static T* require(T* handle, const char* call) {
    if (handle == nullptr) throw std::runtime_error(std::string(call) + " returned NULL");
    return handle;
  }
  static void check(int flag, const char* call) {
    if (flag < 0) throw std::runtime_error(std::string(call) + " failed with flag " + std::to_string(flag));
  }
  void load_initial() { std::copy(y0_.begin(), y0_.end(), N_VGetArrayPointer(y_.get())); }

  RightHandSide rhs_;
  std::vector<double> y0_;
  ContextPtr context_;
  VectorPtr y_;
  NonlinearSolverPtr solver_;
  CvodeMemoryPtr memory_;
};

template <VectorKind Kind>
void step_cvode_adams(benchmark::State& state, const BenchCase& c) {
  CvodeAdams cvode(*c.plain, plain_state(c.initial), Kind);
  for (auto _ : state) {
    const int flag = cvode.step();
    if (flag < 0) {
      state.SkipWithError(("CVode failed with flag " + std::to_string(flag)).c_str());
      return;
    }
  }
  report_particle_costs(state, c.plain->particles(), cvode.evaluations());
  state.counters["last_order"] = cvode.last_order();
}

}  // namespace

void register_cvode_benchmarks(CaseLibrary& cases) {
  // A fixed number of steps from t = 0 in every repetition: both vectors then
  // time the same steps (the same orders and evaluations, bit for bit), where
  // a timed count would take the faster one further, to higher orders, whose
  // Nordsieck updates cost more per step.
  constexpr benchmark::IterationCount kSteps = 400;
  register_case(cases, "cvode/adams-serial", "cloth64", step_cvode_adams<VectorKind::serial>)->Iterations(kSteps);
  register_case(cases, "cvode/adams-odeval", "cloth64", step_cvode_adams<VectorKind::odeval>)->Iterations(kSteps);
}

}  // namespace odeval::bench

// A stop request (RunControl::stop: the command line's Ctrl-C) ends every
// runner with Interrupted at its next check, wherever the time goes: a case
// loop, a fixed-step run, a bisection, a CVODE or GSL reference solve. An
// interrupted reference is not cached.
//
// The stop is requested from inside the run, by a force that contributes
// nothing and requests it at its N-th evaluation, and the test counts the
// force evaluations that follow: at most the rest of one step (fixed-step
// runs check the token every step) or none (the references check it at every
// right-hand side). Counting work rather than seconds keeps the tests exact
// under any load or sanitizer; how long a stop takes in seconds is measured
// from outside by interrupt_cli.py.
#include <odeval/core/integrators/newton_velocity_step.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <sstream>

namespace odeval {

using execution::all_builtin_integrators;
using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using references::output_times;
using references::ReferenceCache;
using references::ReferenceRequest;
using references::ReferenceSource;
using runs::ConvergenceSettings;
using runs::DriftSettings;
using runs::run_convergence;
using runs::run_drift;
using runs::run_stability;
using runs::StabilitySettings;
namespace {

namespace fs = std::filesystem;

// A zero force that requests `stop` at its `trigger`-th evaluation and
// counts the evaluations after that.
class StopAtEvaluation final : public Force {
 public:
  StopAtEvaluation(std::stop_source stop, long trigger) : stop_(std::move(stop)), trigger_(trigger) {}
  std::string describe() const override { return "stop request at evaluation " + std::to_string(trigger_); }
  void accumulate(const ForceInput&, Points) const override {
    if (++evaluations_ == trigger_) stop_.request_stop();
  }
  Real potential_energy(const ForceInput&) const override { return 0; }
  void add_jacobian(const ForceInput&, JacobianSink&) const override {}
  Index jacobian_blocks(Index) const override { return 0; }
  [[nodiscard]] long after_the_request() const { return std::max(0L, evaluations_.load() - trigger_); }
  [[nodiscard]] bool triggered() const { return evaluations_.load() >= trigger_; }

 private:
  mutable std::stop_source stop_;
  long trigger_;
  mutable std::atomic<long> evaluations_{0};
};

// `name` with the stop force added, and the force.
struct Rigged {
  Problem problem;
  std::shared_ptr<const StopAtEvaluation> force;
};

Rigged rigged(const Problem& base, const std::stop_source& stop, long trigger) {
  Rigged r{base, std::make_shared<const StopAtEvaluation>(stop, trigger)};
  r.problem.exact = nullptr;  // the closed form no longer describes it; the reference is numerical
  r.problem.closed_form.reset();
  r.problem.system.add(r.force);
  return r;
}

RunControl control_of(const std::stop_source& stop) {
  RunControl rc;
  rc.jobs = 1;  // one thread: the evaluations after the request are this run's only
  rc.stop = stop.get_token();
  return rc;
}

std::vector<IntegratorChoice> named(std::initializer_list<const char*> names) {
  std::vector<IntegratorChoice> out;
  for (const char* n : names) out.push_back(builtin_integrator(n));
  return out;
}

TEST(Interrupt, ARequestBeforeTheRunEndsItBeforeAnyWork) {
  std::stop_source stop;
  const Rigged r = rigged(make_problem("cloth"), stop, 1);
  stop.request_stop();
  EXPECT_THROW((void)run_convergence({r.problem}, all_builtin_integrators(), {}, control_of(stop)), Interrupted);
  EXPECT_FALSE(r.force->triggered()) << "forces were evaluated after the stop request";
}

// The cloth's GSL rk8pd reference: the request comes during the solve, and
// the solver evaluates no right-hand side after it.
TEST(Interrupt, ConvergenceStopsInsideAGslReferenceSolveAtTheNextRightHandSide) {
  std::stop_source stop;
  ProblemOptions options;
  options.cloth_size = 8;
  const Rigged r = rigged(make_problem("cloth", options), stop, 500);
  ConvergenceSettings s;
  s.reference = "gsl-rk8pd";
  EXPECT_THROW((void)run_convergence({r.problem}, named({"symplectic-euler"}), s, control_of(stop)), Interrupted);
  ASSERT_TRUE(r.force->triggered());
  EXPECT_EQ(r.force->after_the_request(), 0);
}

// cloth-stiff's CVODE BDF reference (KLU): likewise.
TEST(Interrupt, ConvergenceStopsInsideACvodeReferenceSolveAtTheNextRightHandSide) {
  std::stop_source stop;
  const Rigged r = rigged(make_problem("cloth-stiff"), stop, 200);
  ConvergenceSettings s;
  s.reference = "cvode-bdf";
  EXPECT_THROW((void)run_convergence({r.problem}, named({"implicit-euler"}), s, control_of(stop)), Interrupted);
  ASSERT_TRUE(r.force->triggered());
  EXPECT_EQ(r.force->after_the_request(), 0);
}

// A long fixed-step run (no reference): rk4 finishes the step it is in (its
// four stages) and stops.
TEST(Interrupt, DriftStopsAtTheNextStepOfAFixedStepRun) {
  std::stop_source stop;
  const Rigged r = rigged(make_problem("spring-stiff-chain"), stop, 10001);  // inside step 2501
  DriftSettings s;
  s.position_error = false;
  s.dts = {1e-6};
  EXPECT_THROW((void)run_drift({r.problem}, named({"rk4"}), s, control_of(stop)), Interrupted);
  ASSERT_TRUE(r.force->triggered());
  EXPECT_LE(r.force->after_the_request(), 3) << "more than the rest of one rk4 step after the request";
}

// The implicit methods' bisection on cloth-stiff: backward Euler ends the
// Newton iteration of the step it is in, and no other step starts.
TEST(Interrupt, StabilityStopsAtTheNextStepInsideTheBisection) {
  std::stop_source stop;
  const Rigged r = rigged(make_problem("cloth-stiff"), stop, 300);
  StabilitySettings s;
  s.bisect_implicit_on_stiff = true;
  EXPECT_THROW((void)run_stability({r.problem}, named({"implicit-euler"}), s, control_of(stop)), Interrupted);
  ASSERT_TRUE(r.force->triggered());
  // The step in progress runs its Newton iteration to the end, line-search
  // trials included: here (measured) the bisection's second step, h = T / 40,
  // which fails to converge in 50 iterations after 327 evaluations.
  EXPECT_LE(r.force->after_the_request(), NewtonVelocityStep::max_evaluations_per_step(NewtonOptions{}));
}

// An interrupted solve leaves nothing in the cache (no entry, no temporary
// file), and a later request with a fresh token solves it.
TEST(Interrupt, AnInterruptedReferenceIsNotCached) {
  const fs::path dir = fs::temp_directory_path() / ("odeval-interrupt-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::ostringstream warnings;
  ReferenceSource source(ReferenceCache(dir), {"v1.0-0-gabcdef012345", "", "test", "gcc"}, warnings);
  ProblemOptions options;
  options.cloth_size = 8;
  std::stop_source stop;
  const Rigged r = rigged(make_problem("cloth", options), stop, 500);  // inside the solve
  const Problem& p = r.problem;
  const std::vector<Real> times = output_times(p.t0, p.run.t_end, p.run.output_interval);
  EXPECT_THROW((void)source.get(p, times, ReferenceRequest{"gsl-rk8pd"}, stop.get_token()), Interrupted);
  EXPECT_EQ(source.solves(), 0);
  std::size_t files = 0;
  if (fs::exists(dir)) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) files += e.is_regular_file();
  }
  EXPECT_EQ(files, 0u) << "the cache holds files after an interrupted solve";
  // The interrupted entry is gone from the run's table too: this request
  // starts a solve of its own (stopped again at once, to keep the test short).
  std::stop_source again;
  again.request_stop();
  EXPECT_THROW((void)source.get(p, times, ReferenceRequest{"gsl-rk8pd"}, again.get_token()), Interrupted);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace odeval

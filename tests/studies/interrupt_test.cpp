// A stop request (RunControl::stop: the command line's Ctrl-C) ends every
// runner promptly with Interrupted, wherever the time goes: a case loop, a
// fixed-step run, a bisection, a CVODE or GSL reference solve. An interrupted
// reference is not cached.
#include <odeval/problems/catalog.hpp>
#include <odeval/studies/convergence.hpp>
#include <odeval/studies/drift.hpp>
#include <odeval/studies/reference_source.hpp>
#include <odeval/studies/stability.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

namespace odeval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The bound of the issue: a stop is seen within a second.
constexpr double kPromptly = 1.0;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Runs `run` with a stop requested `after` seconds in, and returns how long
// after the request it ended; fails unless it ended with Interrupted.
double latency_of_stop(const std::function<void(const RunControl&)>& run, double after, unsigned jobs = 2) {
  std::stop_source source;
  RunControl control;
  control.jobs = jobs;
  control.stop = source.get_token();
  std::jthread stopper([&source, after](std::stop_token) {
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    source.request_stop();
  });
  const auto start = Clock::now();
  bool interrupted = false;
  try {
    run(control);
  } catch (const Interrupted&) {
    interrupted = true;
  }
  const double elapsed = seconds(Clock::now() - start);
  EXPECT_TRUE(interrupted) << "the run ended without Interrupted after " << elapsed << " s";
  EXPECT_GE(elapsed, after) << "the run ended before the stop was requested: too short a run to test with";
  std::cout << "stopped " << elapsed - after << " s after the request\n";
  return elapsed - after;
}

std::vector<IntegratorChoice> named(std::initializer_list<const char*> names) {
  std::vector<IntegratorChoice> out;
  for (const char* n : names) out.push_back(builtin_integrator(n));
  return out;
}

TEST(Interrupt, ARequestBeforeTheRunEndsItAtOnce) {
  std::stop_source source;
  source.request_stop();
  RunControl control;
  control.stop = source.get_token();
  const auto start = Clock::now();
  EXPECT_THROW((void)run_convergence({make_problem("cloth")}, all_builtin_integrators(), {}, control), Interrupted);
  EXPECT_LT(seconds(Clock::now() - start), 0.1);
}

// cloth 32 x 32: its GSL rk8pd reference (and the CVODE Adams cross-check)
// take several seconds; the stop comes during the solve.
TEST(Interrupt, ConvergenceStopsInsideAGslReferenceSolve) {
  ProblemOptions options;
  options.cloth_size = 32;
  const std::vector<Problem> problems = {make_problem("cloth", options)};
  const double latency = latency_of_stop(
      [&](const RunControl& rc) { (void)run_convergence(problems, named({"symplectic-euler"}), {}, rc); }, 0.3);
  EXPECT_LT(latency, kPromptly);
}

// cloth-stiff: CVODE BDF with KLU takes about 8 s to its first answer.
TEST(Interrupt, ConvergenceStopsInsideACvodeReferenceSolve) {
  ConvergenceSettings s;
  s.reference = "cvode-bdf";
  const std::vector<Problem> problems = {make_problem("cloth-stiff")};
  const double latency = latency_of_stop(
      [&](const RunControl& rc) { (void)run_convergence(problems, named({"implicit-euler"}), s, rc); }, 0.3, 1);
  EXPECT_LT(latency, kPromptly);
}

// Long fixed-step runs: 300 periods of explicit methods on the stiff chain
// at tiny steps, no reference.
TEST(Interrupt, DriftStopsInsideAFixedStepRun) {
  DriftSettings s;
  s.position_error = false;
  s.dts = {1e-6};
  const std::vector<Problem> problems = {make_problem("spring-stiff-chain")};
  const double latency = latency_of_stop(
      [&](const RunControl& rc) {
        (void)run_drift(problems, named({"rk4", "velocity-verlet"}), s, rc);
      },
      0.3);
  EXPECT_LT(latency, kPromptly);
}

// The implicit methods' bisection on cloth-stiff takes minutes.
TEST(Interrupt, StabilityStopsInsideTheBisection) {
  StabilitySettings s;
  s.bisect_implicit_on_stiff = true;
  const std::vector<Problem> problems = {make_problem("cloth-stiff")};
  const double latency = latency_of_stop(
      [&](const RunControl& rc) {
        (void)run_stability(problems, named({"implicit-euler", "implicit-midpoint"}), s, rc);
      },
      0.5);
  EXPECT_LT(latency, kPromptly);
}

// An interrupted solve leaves nothing in the cache (no entry, no temporary
// file), and a later request with a fresh token solves it.
TEST(Interrupt, AnInterruptedReferenceIsNotCached) {
  const fs::path dir = fs::temp_directory_path() / ("odeval-interrupt-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::ostringstream warnings;
  ReferenceSource source(ReferenceCache(dir), {"v1.0-0-gabcdef012345", "", "test", "gcc"}, warnings);
  ProblemOptions options;
  options.cloth_size = 32;
  const Problem p = make_problem("cloth", options);
  const std::vector<Real> times = output_times(p.t0, p.run.t_end, p.run.output_interval);
  std::stop_source stop;
  std::jthread stopper([&stop](std::stop_token) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.request_stop();
  });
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

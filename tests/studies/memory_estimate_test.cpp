// The memory estimate: hand-computed figures for small cases, the default
// study far below any machine's memory, the refusal's message.
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/memory_estimate.hpp>

#include <gtest/gtest.h>

namespace odeval {

using execution::all_builtin_integrators;
using runs::available_memory_bytes;
using runs::convergence_memory;
using runs::drift_memory;
using runs::format_bytes;
using runs::integration_memory;
using runs::memory_refusal;
using runs::MemoryEstimate;
using runs::reference_memory;
using runs::stability_memory;
using runs::trajectories_memory;
namespace {

std::vector<Problem> catalog() {
  std::vector<Problem> out;
  for (const auto& e : problem_catalog()) out.push_back(make_problem(e.name));
  return out;
}

TEST(MemoryEstimate, SmallCasesMatchTheFiguresWorkedByHand) {
  // spring: 2 particles (the pinned anchor and the mass), a State of
  // 6 x 2 = 12 reals = 96 bytes.
  const Problem spring = make_problem("spring");
  ASSERT_EQ(spring.system.size(), 2);
  // The closed form at 10 output times: 10 states and times, twice (the
  // copy while it is cached): 2 x 10 x (96 + 8) = 2080 bytes.
  EXPECT_DOUBLE_EQ(reference_memory(spring, "closed-form", 10, false).total(), 2080);
  // GSL rk8pd adds 20 work vectors of 96 bytes: 2080 + 1920 = 4000.
  EXPECT_DOUBLE_EQ(reference_memory(spring, "gsl-rk8pd", 10, false).total(), 4000);
  // Backward Euler: 6 states of Newton vectors (576 bytes) and, at 2
  // particles, the dense 6 x 6 step matrix and its LU: 2 x 36 x 8 = 576.
  EXPECT_DOUBLE_EQ(integration_memory(spring, "implicit-euler").total(), 1152);
  // rk4: the state and three more: 4 x 96 = 384.
  EXPECT_DOUBLE_EQ(integration_memory(spring, "rk4").total(), 384);
}

TEST(MemoryEstimate, CvodeBdfCountsTheDenseJacobianUpToAHundredParticles) {
  // cloth 10 x 10 = 100 particles: (6 x 100)^2 reals, twice = 5.76 MB.
  ProblemOptions options;
  options.cloth_size = 10;
  const MemoryEstimate e = reference_memory(make_problem("cloth", options), "cvode-bdf", 1, false);
  double dense = 0;
  for (const auto& t : e.terms) {
    if (t.what.find("dense Jacobian") != std::string::npos) dense = t.bytes;
  }
  EXPECT_DOUBLE_EQ(dense, 2 * 600.0 * 600.0 * 8);
}

// The default study's phases on the whole catalog at 2 jobs need well under
// a gigabyte: no machine that builds odeval refuses it.
TEST(MemoryEstimate, TheDefaultStudyFitsWithAWideMargin) {
  const std::vector<Problem> problems = catalog();
  const auto integrators = all_builtin_integrators();
  MemoryEstimate study = convergence_memory(problems, integrators, {}, 2);
  study.add(drift_memory(problems, integrators, {}, 2));
  study.add(stability_memory(problems, integrators, 2));
  study.add(trajectories_memory({make_problem("cloth")}, integrators, 3));
  EXPECT_LT(study.total(), 1e9) << study.largest(5);
  EXPECT_TRUE(memory_refusal(study, "the default study", 4e9).empty());
  std::cout << "default study: about " << format_bytes(study.total()) << " (" << study.largest(3) << ")\n";
}

TEST(MemoryEstimate, ARefusalNamesTheInputTheEstimateAndTheMachine) {
  MemoryEstimate e;
  e.add("trajectory CSV, 1e+16 rows", 7e18);
  e.add("rk4 state and stages", 384);
  const std::string why = memory_refusal(e, "--dt 1e-15", 24e9);
  EXPECT_EQ(why,
            "--dt 1e-15 needs about 7.0 EB (trajectory CSV, 1e+16 rows: 7.0 EB; rk4 state and stages: 384 bytes), "
            "more than this machine's 24.0 GB of memory");
  EXPECT_TRUE(memory_refusal(e, "x", std::nullopt).empty());  // unknown memory: nothing refused
  EXPECT_EQ(format_bytes(2.9e12), "2.9 TB");
  EXPECT_EQ(format_bytes(999), "999 bytes");
}

TEST(MemoryEstimate, TheMachineHasSomeMemory) {
  const auto bytes = available_memory_bytes();
  ASSERT_TRUE(bytes.has_value());
  EXPECT_GT(*bytes, 1e8);
}

}  // namespace
}  // namespace odeval

// The stability study on xpbd. Its prediction alone is symplectic Euler's
// (limit h w = 2); the projection of the springs removes the limit: the
// converged substep is backward Euler's, and the chain's one-step map with
// finite sweeps stays stable (docs/xpbd.md). The linearised force the study
// builds its one-step map from is no spring network, so xpbd must get no
// map: with one, the study reported the prediction's limit as the theory's
// (2 / w_max on a chain stable up to 10^4 times that).
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>
#include <odeval/runs/linear_step_map.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

namespace odeval {

using execution::builtin_integrator;
using execution::RunControl;
using runs::LinearStepMap;
using runs::run_stability;
using runs::stable_at;
namespace {

constexpr const char* kSettings[] = {"xpbd", "xpbd:substeps=10,iterations=1"};

TEST(XpbdStability, HasNoLinearisedMapOnSpringProblems) {
  for (const char* name : kSettings) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(LinearStepMap::make(make_problem("spring"), builtin_integrator(name), 0.1));
    EXPECT_FALSE(LinearStepMap::make(make_problem("spring-stiff-chain"), builtin_integrator(name), 1e-4));
  }
  // The methods that step through the springs' force keep theirs.
  EXPECT_TRUE(LinearStepMap::make(make_problem("spring"), builtin_integrator("symplectic-euler"), 0.1));
}

// Past symplectic Euler's limit, where the prediction alone would diverge.
TEST(XpbdStability, StableOnTheStiffChainFarAboveTheExplicitLimit) {
  const Problem p = make_problem("spring-stiff-chain");
  const Real w = largest_frequency(p.system, p.initial, p.t0);
  for (const char* name : kSettings) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(stable_at(p, builtin_integrator(name), 4 / w, p.scales.time, 10));
    EXPECT_TRUE(stable_at(p, builtin_integrator(name), 400 / w, p.scales.time, 10));
  }
  EXPECT_FALSE(stable_at(p, builtin_integrator("symplectic-euler"), 4 / w, p.scales.time, 10));
}

TEST(XpbdStability, TheSpringHasNoTheoreticalLimitAndNoLimitIsFound) {
  const auto r = run_stability({make_problem("spring")},
                               {builtin_integrator(kSettings[0]), builtin_integrator(kSettings[1])}, {}, RunControl{2});
  ASSERT_EQ(r.cases.size(), 2u);
  for (const auto& c : r.cases) {
    SCOPED_TRACE(c.integrator);
    EXPECT_FALSE(c.theoretical_dt);
    EXPECT_FALSE(c.linear_dt);
    EXPECT_EQ(c.theory_note.rfind("no step limit on linear spring chains", 0), 0u) << c.theory_note;
    EXPECT_STREQ(runs::stability_verdict(c, runs::theory_tolerance({})), "no_limit_found");
  }
}

}  // namespace
}  // namespace odeval

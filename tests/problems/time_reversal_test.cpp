// Time reversal: a symmetric one-step method satisfies Phi_{-h} = Phi_h^{-1},
// so n steps of h followed by n steps of -h return to the initial state, up
// to the rounding of 2n steps (and, for an implicit method, its Newton
// tolerance). A method that is not symmetric comes back off by its local
// error summed over the run: the test tells the two apart.
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace odeval {
namespace {

constexpr Real kEps = std::numeric_limits<Real>::epsilon();

struct RoundTrip {
  Real error = 0;  // max(|x - x0| / L, |v - v0| / V) over the particles
  std::int64_t steps = 0;
  std::string failure;  // a step that failed or left a non-finite state, either way
};

// n steps forward from t0, then n steps back from t0 + n h.
RoundTrip forward_then_back(const Problem& p, const std::string& integrator, Real h, std::int64_t n) {
  auto stepper = make_integrator(integrator);
  State s = p.initial;
  RoundTrip r;
  r.steps = 2 * n;
  const auto there = integrate(p.system, *stepper, s, p.t0, h, n);
  const auto back = integrate(p.system, *stepper, s, p.t0 + static_cast<Real>(n) * h, -h, n);
  for (const auto& leg : {there, back}) {
    if (leg.diverged && r.failure.empty()) r.failure = leg.failure.empty() ? "a non-finite state" : leg.failure;
  }
  for (Index i = 0; i < s.size(); ++i) {
    r.error = std::max(r.error, (s.x().col(i) - p.initial.x().col(i)).norm() / p.scales.length);
    r.error = std::max(r.error, (s.v().col(i) - p.initial.v().col(i)).norm() / p.scales.velocity);
  }
  return r;
}

// The step and count of each problem's round trip: its coarsest convergence
// step (inside the stability of every method the ladder runs), 400 steps each
// way.
std::tuple<Real, std::int64_t> plan(const Problem& p) { return {p.run.dt_max, 400}; }

// Rounding: each of the 2n steps rounds the state by a few ulp of its own
// magnitude, which in scale units is eps times max(|x| / L, |v| / V) (a chain
// 10 lengths long rounds 10 times more per length than a unit spring), and
// the errors add at worst linearly. 64 eps a step covers the few operations
// of a step and the amplification of a bounded, non-chaotic motion over the
// run. The implicit midpoint rule adds its Newton tolerance: each step stops
// within 1e-12 of the velocity in the step.
Real rounding_bound(const Problem& p, const std::string& integrator, std::int64_t steps) {
  const Real x = p.initial.x().cwiseAbs().maxCoeff() / p.scales.length;
  const Real v = p.initial.v().cwiseAbs().maxCoeff() / p.scales.velocity;
  Real per_step = 64 * kEps * std::max({Real{1}, x, v});
  if (integrator == "implicit-midpoint") per_step += 1e-12 * std::max(Real{1}, v);
  return per_step * static_cast<Real>(steps);
}

using Case = std::tuple<std::string, std::string>;  // problem, integrator

class SymmetricIntegrator : public ::testing::TestWithParam<Case> {};

TEST_P(SymmetricIntegrator, ReturnsToTheInitialStateWithinRoundingGrowth) {
  const auto& [problem, integrator] = GetParam();
  const Problem p = make_problem(problem);
  const auto [h, n] = plan(p);
  const RoundTrip r = forward_then_back(p, integrator, h, n);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_LE(r.error, rounding_bound(p, integrator, r.steps)) << problem << " " << integrator << " h " << h;
}

// The control: the same round trip with a method that is not symmetric ends
// far from where it started (or cannot make it back: backward Euler's Newton
// iteration fails on the way back through Kepler's pericentre), so the test
// above measures symmetry.
class AsymmetricIntegrator : public ::testing::TestWithParam<Case> {};

TEST_P(AsymmetricIntegrator, DoesNotReturnToTheInitialState) {
  const auto& [problem, integrator] = GetParam();
  const Problem p = make_problem(problem);
  const auto [h, n] = plan(p);
  const RoundTrip r = forward_then_back(p, integrator, h, n);
  if (!r.failure.empty()) return;
  EXPECT_GT(r.error, 1e3 * rounding_bound(p, "velocity-verlet", r.steps)) << problem << " " << integrator;
}

// The undamped built-in problems: a damped one is not reversible for the
// explicit compositions (their damping term is not evaluated symmetrically).
const auto kProblems = ::testing::Values("spring", "kepler-eccentric", "spring-stiff-chain", "figure-eight");

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = std::get<0>(info.param) + "_" + std::get<1>(info.param);
  for (char& ch : n) ch = ch == '-' ? '_' : ch;
  return n;
}

INSTANTIATE_TEST_SUITE_P(Catalog, SymmetricIntegrator,
                         ::testing::Combine(kProblems,
                                            ::testing::Values("velocity-verlet", "forest-ruth", "implicit-midpoint")),
                         case_name);

INSTANTIATE_TEST_SUITE_P(Catalog, AsymmetricIntegrator,
                         ::testing::Combine(kProblems, ::testing::Values("explicit-euler", "symplectic-euler", "rk4",
                                                                         "implicit-euler")),
                         case_name);

}  // namespace
}  // namespace odeval

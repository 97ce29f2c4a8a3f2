// Along a CVODE solution of a damped spring chain (pinned at one end, under
// gravity) the energy decreases monotonically, and energy + dissipated work
// W(t) = int_0^t P dt (composite Simpson over the output times) is constant:
// |E(t) + W(t) - E(0)| <= 1e-8 k l^2 (docs/physics.md and docs/metrics.md).

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace odeval::testing {
namespace {

struct Chain {
  ParticleSystem system;
  State initial;
  Real energy_scale;  // k l^2
};

// n particles of mass m, particle 0 pinned at the origin, springs (k, l, nu)
// between neighbours, laid out horizontally at rest length: the chain swings
// down under gravity and its oscillations are damped.
Chain damped_chain(Index n, Real m, Real k, Real l, Real nu) {
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  pinned[0] = true;
  ParticleSystem system(VectorX::Constant(n, m), pinned);
  std::vector<Spring> springs;
  for (Index i = 0; i + 1 < n; ++i) springs.push_back({i, i + 1, k, l, nu});
  system.add(std::make_shared<SpringNetwork>(springs, n));
  system.add(std::make_shared<UniformGravity>());
  State s(n);
  for (Index i = 0; i < n; ++i) s.x().col(i) = Vec3(l * static_cast<Real>(i), 0, 0.1 * l * static_cast<Real>(i % 2));
  return {std::move(system), std::move(s), k * l * l};
}

void check_energy_budget(const char* reference_name, const std::string& linear_solver) {
  const Index n = 6;
  // Damping ratio of a single spring mode nu / (2 sqrt(k m)) = 0.3.
  const Real k = 200, l = 0.25, m = 0.05, nu = 2;
  const Chain chain = damped_chain(n, m, k, l, nu);
  // Span 2 s (several swings; the springs' period is 2 pi sqrt(m / k) = 0.1 s),
  // 4000 intervals: Simpson's O(h^4) error is ~1e-12 of the work.
  const int intervals = 4000;
  const Real span = 2;
  std::vector<Real> times(intervals + 1);
  for (int i = 0; i <= intervals; ++i) times[static_cast<std::size_t>(i)] = span * i / intervals;
  ReferenceOptions options;
  options.length_scale = l;
  options.velocity_scale = std::sqrt(9.81 * l * static_cast<Real>(n));
  options.linear_solver = linear_solver;
  const ReferenceSolution solution =
      make_reference(reference_name, options)->solve(chain.system, chain.initial, 0, times);

  std::vector<Real> energy(times.size()), power(times.size());
  Real magnitude = 0;  // size of the terms of E: the roundoff of E is ~eps times this
  for (std::size_t i = 0; i < times.size(); ++i) {
    energy[i] = chain.system.energy(solution.states[i]);
    power[i] = chain.system.dissipated_power(solution.states[i]);
    magnitude = std::max(magnitude, chain.system.kinetic_energy(solution.states[i]) +
                                        std::abs(chain.system.potential_energy(solution.states[i])));
  }
  const Real E_s = chain.energy_scale;

  // Monotone decrease: no increase between outputs beyond a roundoff allowance of E.
  Real worst_increase = 0;
  for (std::size_t i = 1; i < energy.size(); ++i) worst_increase = std::max(worst_increase, energy[i] - energy[i - 1]);
  const Real roundoff = 64 * std::numeric_limits<Real>::epsilon() * magnitude;
  EXPECT_LE(worst_increase, roundoff) << reference_name;
  EXPECT_LT(energy.back(), energy.front() - 0.01 * E_s) << "the chain must actually dissipate";

  // Budget, at every even output (Simpson over pairs of intervals).
  Real work = 0;
  Real worst_budget = 0;
  const Real h = span / intervals;
  for (std::size_t i = 2; i < times.size(); i += 2) {
    work += h / 3 * (power[i - 2] + 4 * power[i - 1] + power[i]);
    worst_budget = std::max(worst_budget, std::abs(energy[i] + work - energy[0]) / E_s);
  }
  std::printf(
      "  %-11s %-6s max energy increase %.2e (roundoff allowance %.2e), budget %.2e (bound 1e-8), W = %.3f E_s\n",
      reference_name, linear_solver.c_str(), worst_increase, roundoff, worst_budget, work / E_s);
  EXPECT_LE(worst_budget, 1e-8) << reference_name;
}

TEST(EnergyBudget, DampedChainAlongCvodeBdf) { check_energy_budget("cvode-bdf", ""); }
TEST(EnergyBudget, DampedChainAlongCvodeBdfKlu) { check_energy_budget("cvode-bdf", "klu"); }
TEST(EnergyBudget, DampedChainAlongCvodeAdams) { check_energy_budget("cvode-adams", ""); }

}  // namespace
}  // namespace odeval::testing

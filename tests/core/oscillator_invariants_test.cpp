// Exact discrete invariants of the Euler methods on the harmonic oscillator
// (docs/integrators.md), with xi the displacement from rest, w^2 = k / m:
//   symplectic-euler (velocity first) conserves  v^2 + w^2 xi^2 - h w^2 xi v,
//   symplectic-euler-x (position first) conserves v^2 + w^2 xi^2 + h w^2 xi v,
//   explicit-euler multiplies v^2 + w^2 xi^2 by (1 + h^2 w^2) every step.
#include "support/systems.hpp"

#include <odeval/core/integrator_catalog.hpp>

#include <gtest/gtest.h>

namespace odeval {
namespace {

constexpr Real kK = 9, kM = 0.25, kRest = 10, kH = 0.01;
constexpr Real kW2 = kK / kM;  // w = 6, h w = 0.06

Real displacement(const State& s) { return s.x()(0, 1) - kRest; }
Real velocity(const State& s) { return s.v()(0, 1); }

Real modified_energy(const State& s, Real sign) {
  const Real xi = displacement(s), v = velocity(s);
  return v * v + kW2 * xi * xi + sign * kH * kW2 * xi * v;
}

void expect_conserved(const char* name, Real sign) {
  auto osc = testing::oscillator(kK, kM, kRest, 1.0, 2.0);
  auto integrator = make_integrator(name);
  const Real e0 = modified_energy(osc.state, sign);
  Real worst = 0;
  for (int k = 0; k < 100000; ++k) {
    integrator->step(osc.system, osc.state, k * kH, kH);
    worst = std::max(worst, std::abs(modified_energy(osc.state, sign) - e0) / e0);
  }
  EXPECT_LE(worst, 1e-12) << name;
  // The plain energy is not conserved: it oscillates at O(h w), which the
  // check above must not be blind to.
  const Real plain =
      velocity(osc.state) * velocity(osc.state) + kW2 * displacement(osc.state) * displacement(osc.state);
  EXPECT_GT(std::abs(plain - e0) / e0, 1e-5) << name;
}

TEST(OscillatorInvariant, SymplecticEulerConservesItsModifiedEnergy) { expect_conserved("symplectic-euler", -1); }

TEST(OscillatorInvariant, PositionFirstSymplecticEulerConservesItsOwn) { expect_conserved("symplectic-euler-x", +1); }

TEST(OscillatorInvariant, ExplicitEulerMultipliesEnergyByOnePlusH2W2) {
  auto osc = testing::oscillator(kK, kM, kRest, 1.0, 2.0);
  auto integrator = make_integrator("explicit-euler");
  const Real factor = 1 + kH * kH * kW2;
  Real previous = modified_energy(osc.state, 0);
  for (int k = 0; k < 500; ++k) {  // amplitude grows 2.5-fold, well below the rest length
    integrator->step(osc.system, osc.state, k * kH, kH);
    const Real e = modified_energy(osc.state, 0);
    ASSERT_NEAR(e / previous, factor, 1e-12) << "step " << k;
    previous = e;
  }
}

}  // namespace
}  // namespace odeval

// One step of each integrator against its formula, worked out by hand on the
// linear oscillator a = -w^2 xi (w^2 = 4), from xi = 1, v = 0.5, h = 0.1.
#include "support/systems.hpp"

#include <odeval/core/integrator_catalog.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace odeval {
namespace {

constexpr Real kW2 = 4, kXi = 1, kV = 0.5, kH = 0.1, kRest = 1;

struct Expected {
  const char* name;
  Real xi;
  Real v;
};

// The step on a scalar oscillator, written out independently of core.
void verlet(Real& x, Real& v, Real h) {
  v -= h / 2 * kW2 * x;
  x += h * v;
  v -= h / 2 * kW2 * x;
}

Expected forest_ruth_by_hand() {
  const Real c = std::cbrt(2.0);
  const Real w1 = 1 / (2 - c), w0 = -c / (2 - c);
  Real x = kXi, v = kV;
  verlet(x, v, w1 * kH);
  verlet(x, v, w0 * kH);
  verlet(x, v, w1 * kH);
  return {"forest-ruth", x, v};
}

class OneStep : public ::testing::TestWithParam<Expected> {};

TEST_P(OneStep, MatchesTheFormula) {
  const Expected e = GetParam();
  auto osc = testing::oscillator(kW2, 1.0, kRest, kXi, kV);
  auto integrator = make_integrator(e.name);
  integrator->step(osc.system, osc.state, 0.0, kH);
  EXPECT_NEAR(osc.state.x()(0, 1) - kRest, e.xi, 1e-14);
  EXPECT_NEAR(osc.state.v()(0, 1), e.v, 1e-14);
  EXPECT_EQ(osc.state.x().col(0), Vec3::Zero());
}

// RK4 on y' = A y is y + hAy + h^2A^2y/2 + h^3A^3y/6 + h^4A^4y/24 with
// A^2 = -w^2 I: xi' = (1 - w^2h^2/2 + w^4h^4/24) xi + (h - w^2h^3/6) v.
constexpr Real kC0 = 1 - kW2 * kH * kH / 2 + kW2 * kW2 * kH * kH * kH * kH / 24;
constexpr Real kC1 = kH - kW2 * kH * kH * kH / 6;

INSTANTIATE_TEST_SUITE_P(HandComputed, OneStep,
                         ::testing::Values(
                             // x' = 1 + 0.1 * 0.5, v' = 0.5 - 0.1 * 4 * 1
                             Expected{"explicit-euler", 1.05, 0.1},
                             // v' = 0.5 - 0.4 = 0.1, x' = 1 + 0.1 * 0.1
                             Expected{"symplectic-euler", 1.01, 0.1},
                             // x' = 1.05, v' = 0.5 - 0.1 * 4 * 1.05
                             Expected{"symplectic-euler-x", 1.05, 0.08},
                             // v_half = 0.5 - 0.05 * 4 = 0.3, x' = 1.03, v' = 0.3 - 0.05 * 4 * 1.03
                             Expected{"velocity-verlet", 1.03, 0.094},
                             Expected{"rk4", kC0* kXi + kC1* kV, kC0* kV - kW2* kC1* kXi}, forest_ruth_by_hand()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace odeval

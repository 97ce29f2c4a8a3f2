// The driven force F cos(W t + phi), the driven oscillator's closed form and
// the two driven springs: the closed form checked against the equation it
// solves (not against an integrator), and the force's signed power against
// the energy budget along that closed form.
#include <odeval/core/forces/driven.hpp>
#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace odeval {
namespace {

TEST(DrivenForce, AddsTheDriveToTheListedParticlesOnly) {
  const DrivenForce drive({0, 2}, Vec3(1, -2, 0.5), 3, 0.25, 3);
  EXPECT_TRUE(drive.time_dependent());
  EXPECT_FALSE(drive.velocity_dependent());
  Matrix3X x = Matrix3X::Zero(3, 3), v = Matrix3X::Ones(3, 3), f = Matrix3X::Zero(3, 3);
  const VectorX mass = VectorX::Ones(3);
  const Real t = 0.7, c = std::cos(3 * t + 0.25);
  drive.accumulate({t, x, v, mass}, f);
  EXPECT_EQ(f.col(0), Vec3(1, -2, 0.5) * c);
  EXPECT_EQ(f.col(1), Vec3::Zero());
  EXPECT_EQ(f.col(2), Vec3(1, -2, 0.5) * c);
  // The power it feeds in, booked as dissipated with the opposite sign.
  EXPECT_NEAR(drive.dissipated_power({t, x, v, mass}), -2 * (1 - 2 + 0.5) * c, 1e-15);
  EXPECT_EQ(drive.potential_energy({t, x, v, mass}), 0);
}

TEST(DrivenForce, RefusesParticlesOutsideTheSystemOrListedTwiceAndANegativeFrequency) {
  EXPECT_THROW(DrivenForce({3}, Vec3::UnitX(), 1, 0, 3), std::invalid_argument);
  EXPECT_THROW(DrivenForce({1, 1}, Vec3::UnitX(), 1, 0, 3), std::invalid_argument);
  EXPECT_THROW(DrivenForce({}, Vec3::UnitX(), 1, 0, 3), std::invalid_argument);
  EXPECT_THROW(DrivenForce({0}, Vec3::UnitX(), -1, 0, 3), std::invalid_argument);
  EXPECT_THROW(DrivenForce({0}, Vec3::UnitX(), 1, std::nan(""), 3), std::invalid_argument);
}

// xi'' by central differences of the closed form, in long double.
void expect_solves_its_equation(const closed_form::DrivenOscillator1D& d) {
  const closed_form::BasicDrivenOscillator1D<long double> o = closed_form::scalar_cast<long double>(d);
  const auto [x0, v0] = o.at(0);
  EXPECT_NEAR(static_cast<double>(x0), d.xi0, 1e-15);
  EXPECT_NEAR(static_cast<double>(v0), d.v0, 1e-15);
  const long double e = 1e-4L;
  for (long double t : {0.3L, 2.0L, 7.7L, 40.0L}) {
    const auto [xm, vm] = o.at(t - e);
    const auto [x, v] = o.at(t);
    const auto [xp, vp] = o.at(t + e);
    EXPECT_NEAR(static_cast<double>((xp - xm) / (2 * e)), static_cast<double>(v), 1e-8) << "t = " << t;
    const long double acc = (xp - 2 * x + xm) / (e * e);
    const long double residual = o.m * acc + o.c * v + o.k * x - o.F * std::cos(o.W * t + o.phi);
    EXPECT_NEAR(static_cast<double>(residual), 0, 1e-6) << "t = " << t;
  }
}

TEST(DrivenOscillator, TheClosedFormSolvesTheDrivenEquationFromItsInitialState) {
  expect_solves_its_equation({1, 1, 0, 0.3, 1.7, 0.25, 0.3, 0.4});    // undamped, off resonance
  expect_solves_its_equation({1, 1, 0.2, 0.3, 1.7, 0.25, 0.3, 0.4});  // damped
  expect_solves_its_equation({4, 2, 0.5, -1, 1.41, 2, -0.1, 0.7});    // resonant frequency, damped
}

TEST(DrivenOscillator, UndampedAtResonanceHasNoBoundedClosedForm) {
  EXPECT_THROW((void)closed_form::DrivenOscillator1D({1, 1, 0, 0.3, 1, 0, 0.3, 0.4}).at(1), std::invalid_argument);
}

// E(t) + W(t) - E(0) along the exact motion, W by Simpson's rule on a fine
// grid: zero to quadrature error when the force's signed power is right.
Real budget_defect(const Problem& p, Real t_end) {
  constexpr int n = 20000;
  const Real h = (t_end - p.t0) / n;
  const auto power = [&](Real t) { return p.system.dissipated_power(p.exact(t), t); };
  Real work = power(p.t0) + power(t_end);
  for (int i = 1; i < n; ++i) work += (i % 2 ? 4 : 2) * power(p.t0 + i * h);
  work *= h / 3;
  const Real e0 = p.system.energy(p.initial, p.t0);
  return (p.system.energy(p.exact(t_end), t_end) + work - e0) / p.scales.energy;
}

TEST(DrivenSprings, TheDriveFeedsInWhatTheEnergyBudgetBooks) {
  for (const char* name : {"spring-driven", "spring-driven-damped"}) {
    const Problem p = make_problem(name);
    EXPECT_FALSE(p.conserves_energy) << name;
    EXPECT_FALSE(p.conserves_angular_momentum) << name;
    EXPECT_TRUE(p.system.time_dependent()) << name;
    const Real t = p.t0 + 3.3 * p.scales.time;
    // The energy itself changes by a good part of the scale...
    EXPECT_GT(std::abs(p.system.energy(p.exact(t), t) - p.system.energy(p.initial, p.t0)) / p.scales.energy, 1e-2)
        << name;
    // ... and the budget closes.
    EXPECT_NEAR(budget_defect(p, t), 0, 1e-10) << name;
  }
}

TEST(DrivenSprings, TheDampedOneSettlesOnItsSteadyState) {
  // After 60 time units the transient is e^{-6} = 2.5e-3 of itself: the
  // amplitude is the steady state's F / |Z| = 0.3 / |1 - 1.7^2 + 0.34 i|.
  const Problem p = make_problem("spring-driven-damped");
  const Real steady = 0.3 / std::hypot(1 - 1.7 * 1.7, 0.2 * 1.7);
  Real peak = 0;
  for (int i = 0; i < 2000; ++i) {
    const Real t = 60 + i * 0.01;
    peak = std::max(peak, std::abs(p.exact(t).x()(0, 1) - 10));
  }
  EXPECT_NEAR(peak, steady, 2e-3);
}

TEST(DrivenSprings, AreTheSameForceInLongDoubleAndFloat) {
  const Problem p = make_problem("spring-driven");
  const auto wide = scalar_cast<long double>(p.system);
  const auto narrow = scalar_cast<float>(p.system);
  Matrix3X a(3, 2);
  p.system.accelerations(1.3, p.initial.x(), p.initial.v(), a);
  typename Shapes<long double>::Matrix3X al(3, 2);
  wide.accelerations(1.3L, p.initial.x().cast<long double>(), p.initial.v().cast<long double>(), al);
  typename Shapes<float>::Matrix3X af(3, 2);
  narrow.accelerations(1.3f, p.initial.x().cast<float>(), p.initial.v().cast<float>(), af);
  EXPECT_NEAR(static_cast<double>(al(0, 1)), a(0, 1), 1e-15);
  EXPECT_NEAR(static_cast<double>(af(0, 1)), a(0, 1), 1e-6);
}

const std::string kTwo = R"([{"mass": 1, "position": [0, 0, 0], "pinned": true}, {"mass": 1, "position": [1, 0, 0]}])";

std::string driven_scene(const std::string& drive) {
  return R"({"schema_version": 1, "particles": )" + kTwo + R"(, "forces": [)" + drive + "]}";
}

std::string rejection(const std::string& text) {
  try {
    (void)parse_scene(text, "bad.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(DrivenScene, ReadsTheDriveAndDerivesThatNothingIsConserved) {
  const Problem p =
      parse_scene(driven_scene(R"({"type": "driven", "particles": [1], "F": [0.5, 0, 0], "W": 2})"), "driven.json");
  ASSERT_EQ(p.system.forces().size(), 1u);
  const auto* d = dynamic_cast<const DrivenForce*>(p.system.forces()[0].get());
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->phase(), 0);
  EXPECT_EQ(d->frequency(), 2);
  EXPECT_FALSE(p.conserves_energy);
  EXPECT_FALSE(p.conserves_momentum);
  EXPECT_FALSE(p.conserves_angular_momentum);
}

TEST(DrivenScene, BadDrivesNameThePlaceAndWhatWasExpected) {
  EXPECT_NE(rejection(driven_scene(R"({"type": "driven", "particles": [2], "F": [1, 0, 0], "W": 1})"))
                .find("/forces/0/particles/0"),
            std::string::npos);
  EXPECT_NE(rejection(driven_scene(R"({"type": "driven", "particles": [1, 1], "F": [1, 0, 0], "W": 1})"))
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(rejection(driven_scene(R"({"type": "driven", "particles": [], "F": [1, 0, 0], "W": 1})"))
                .find("a non-empty array of particle indices"),
            std::string::npos);
  EXPECT_NE(rejection(driven_scene(R"({"type": "driven", "particles": [1], "W": 1})")).find("/forces/0"),
            std::string::npos);
  EXPECT_NE(
      rejection(driven_scene(R"({"type": "driven", "particles": [1], "F": [1, 0, 0], "W": -1})")).find("/forces/0/W"),
      std::string::npos);
}

}  // namespace
}  // namespace odeval

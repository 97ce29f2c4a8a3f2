// The accuracy bars: each reference at its default tolerances
// against the closed forms, errors as in docs/metrics.md (maximum over 211
// output times spread over the span of the maximum over particles of the
// scaled absolute error). The bounds are set in advance, not measured here.

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace odeval::testing {
namespace {

void expect_within(const std::string& reference, const std::string& problem, const ScaledErrors& e, Real bound) {
  std::printf("  %-12s %-28s position %.2e  velocity %.2e  (bound %.0e)\n", reference.c_str(), problem.c_str(),
              e.position, e.velocity, bound);
  EXPECT_LE(e.position, bound) << reference << " on " << problem;
  EXPECT_LE(e.velocity, bound) << reference << " on " << problem;
}

constexpr Real kCvodeOscillatorBound = 1e-9;
constexpr Real kGslOscillatorBound = 1e-11;

TEST(AccuracyBars, HarmonicOscillatorOverTenPeriods) {
  const ExactProblem p = spring_oscillator(1, 1, 0, 1, 0.5, 10);
  expect_within("cvode-adams", "harmonic", solve_and_measure("cvode-adams", p), kCvodeOscillatorBound);
  expect_within("cvode-bdf", "harmonic", solve_and_measure("cvode-bdf", p), kCvodeOscillatorBound);
  expect_within("gsl-rk8pd", "harmonic", solve_and_measure("gsl-rk8pd", p), kGslOscillatorBound);
}

TEST(AccuracyBars, HarmonicOscillatorOtherFrequency) {
  // k / m = 40: w0 = 6.3, ten periods in 10 time units.
  const ExactProblem p = spring_oscillator(20, 0.5, 0, -0.7, 2, 10);
  expect_within("cvode-adams", "harmonic w0=6.3", solve_and_measure("cvode-adams", p), kCvodeOscillatorBound);
  expect_within("cvode-bdf", "harmonic w0=6.3", solve_and_measure("cvode-bdf", p), kCvodeOscillatorBound);
  expect_within("gsl-rk8pd", "harmonic w0=6.3", solve_and_measure("gsl-rk8pd", p), kGslOscillatorBound);
}

// Damping ratio zeta = c / (2 sqrt(k m)): 0.25 (under), 1 (critical), 2.5 (over).
// Ten time scales 2 pi / w0 each.
class DampedOscillatorBars : public ::testing::TestWithParam<Real> {};

TEST_P(DampedOscillatorBars, AllReferencesWithinTheirBounds) {
  const Real zeta = GetParam();
  const Real k = 1, m = 1;
  const Real c = 2 * zeta * std::sqrt(k * m);
  const ExactProblem p = spring_oscillator(k, m, c, 1, 0.5, 10);
  const std::string name = "damped zeta=" + std::to_string(zeta).substr(0, 4);
  expect_within("cvode-adams", name, solve_and_measure("cvode-adams", p), kCvodeOscillatorBound);
  expect_within("cvode-bdf", name, solve_and_measure("cvode-bdf", p), kCvodeOscillatorBound);
  expect_within("gsl-rk8pd", name, solve_and_measure("gsl-rk8pd", p), kGslOscillatorBound);
}

INSTANTIATE_TEST_SUITE_P(Regimes, DampedOscillatorBars, ::testing::Values(Real{0.25}, Real{1}, Real{2.5}));

constexpr Real kProjectileBound = 1e-10;

TEST(AccuracyBars, FreeFall) {
  // From 10 m, for 1.2 fall times sqrt(2 h / g) (the body passes below 0: no
  // ground here). L = h, V = sqrt(2 g h).
  const Real h = 10, g = 9.81;
  const Real T = std::sqrt(2 * h / g);
  const ExactProblem p =
      projectile(Vec3(0, -g, 0), 2, 0, Vec3(0, h, 0), Vec3::Zero(), 1.2 * T, h, std::sqrt(2 * g * h));
  for (const char* r : {"cvode-adams", "cvode-bdf", "gsl-rk8pd"}) {
    expect_within(r, "free fall", solve_and_measure(r, p), kProjectileBound);
  }
}

TEST(AccuracyBars, ProjectileWithDrag) {
  // Thrown at 14 m/s, 45 degrees, drag time m / c = 2 s, for 3 s (1.5 drag times).
  const Real g = 9.81;
  const ExactProblem p =
      projectile(Vec3(0, -g, 0), 1, 0.5, Vec3(0, 1, 0), Vec3(10, 10, 0), 3, 10, std::sqrt(2 * g * 10));
  for (const char* r : {"cvode-adams", "cvode-bdf", "gsl-rk8pd"}) {
    expect_within(r, "projectile, drag", solve_and_measure(r, p), kProjectileBound);
  }
}

TEST(AccuracyBars, ProjectileWithoutDrag3D) {
  const Real g = 9.81;
  const ExactProblem p = projectile(Vec3(0, 0, -g), 1, 0, Vec3(1, 2, 3), Vec3(3, -4, 12), 2.5, 10, 14);
  for (const char* r : {"cvode-adams", "cvode-bdf", "gsl-rk8pd"}) {
    expect_within(r, "projectile, no drag", solve_and_measure(r, p), kProjectileBound);
  }
}

TEST(AccuracyBars, KeplerEccentricity06OverTenPeriods) {
  const ExactProblem p = kepler(0.6, 10);
  expect_within("cvode-adams", "kepler e=0.6", solve_and_measure("cvode-adams", p), 2e-8);
  expect_within("cvode-bdf", "kepler e=0.6", solve_and_measure("cvode-bdf", p), 3e-7);
  expect_within("gsl-rk8pd", "kepler e=0.6", solve_and_measure("gsl-rk8pd", p), 1e-10);
}

TEST(AccuracyBars, KeplerCircularOverTenPeriods) {
  const ExactProblem p = kepler(0, 10);
  expect_within("cvode-adams", "kepler circular", solve_and_measure("cvode-adams", p), 2e-8);
  expect_within("cvode-bdf", "kepler circular", solve_and_measure("cvode-bdf", p), 3e-7);
  expect_within("gsl-rk8pd", "kepler circular", solve_and_measure("gsl-rk8pd", p), 1e-10);
}

TEST(AccuracyBars, SecondaryGslSteppersAgreeWithTheClosedForm) {
  // Not bars: rkf45 and msbdf at their looser defaults (1e-12)
  // are secondary references; bounds 1e3 x their tolerance over ten periods.
  const ExactProblem p = spring_oscillator(1, 1, 0.5, 1, 0.5, 10);
  expect_within("gsl-rkf45", "damped zeta=0.25", solve_and_measure("gsl-rkf45", p), 1e-9);
  expect_within("gsl-msbdf", "damped zeta=0.25", solve_and_measure("gsl-msbdf", p), 1e-9);
}

TEST(AccuracyBars, DefaultTolerancesAreTheDocumentedOnes) {
  // docs/references.md lists these; a change must be deliberate (and re-run the bars).
  const ExactProblem p = spring_oscillator(1, 1, 0, 1, 0, 1);
  const std::vector<Real> times = output_times(p.span, 3);
  const auto expect_tolerances = [&](const char* name, Real rtol, Real atol) {
    const ReferenceSolution s = make_reference(name)->solve(p.system, p.initial, 0, times);
    EXPECT_EQ(s.relative_tolerance, rtol) << name;
    EXPECT_EQ(s.absolute_tolerance, atol) << name;
    EXPECT_FALSE(s.settings.empty()) << name;
  };
  expect_tolerances("cvode-adams", 1e-14, 1e-14);
  expect_tolerances("cvode-bdf", 1e-14, 1e-14);
  expect_tolerances("gsl-rk8pd", 1e-13, 1e-13);
  expect_tolerances("gsl-rkf45", 1e-12, 1e-12);
  expect_tolerances("gsl-msbdf", 1e-12, 1e-12);
}

}  // namespace
}  // namespace odeval::testing

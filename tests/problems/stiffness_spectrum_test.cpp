// The computed spectrum of the linearised stiffness against frequencies
// known in closed form, against the Gershgorin bound, and dense against
// Lanczos.
#include <odeval/core/forces/springs.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/frequency_bound.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace odeval {
namespace {

// anchor (pinned) - k1 - m1 - k2 - m2 along x, springs at rest length `stretch`
// times their rest length 1.
struct Chain {
  ParticleSystem system;
  State state;
};

Chain two_mass_chain(Real k1, Real k2, Real m1, Real m2, Real stretch = 1) {
  Chain c{ParticleSystem(VectorX{{1.0, m1, m2}}, {true, false, false}), State(3)};
  c.state.x().col(1) = Vec3(stretch, 0, 0);
  c.state.x().col(2) = Vec3(2 * stretch, 0, 0);
  c.system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k1, 1, 0}, {1, 2, k2, 1, 0}}, 3));
  return c;
}

TEST(StiffnessSpectrum, SingleSpringToAnAnchorIsSqrtKOverM) {
  ParticleSystem system(VectorX{{1.0, 0.25}}, {true, false});
  State s(2);
  s.x().col(1) = Vec3(0, 2, 0);  // at rest length: no transverse stiffness
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 9, 2, 0}}, 2));
  EXPECT_NEAR(largest_frequency(system, s), 6, 6e-15);  // sqrt(9 / 0.25)
  EXPECT_NEAR(largest_frequency(system, s, 0, SpectrumMethod::lanczos), 6, 6e-15);
  const VectorX w = linearised_frequencies(system, s);
  ASSERT_EQ(w.size(), 3);  // one free particle: 3 degrees of freedom
  EXPECT_NEAR(w[0], 0, 1e-7);
  EXPECT_NEAR(w[1], 0, 1e-7);
  EXPECT_NEAR(w[2], 6, 6e-15);
}

TEST(StiffnessSpectrum, TwoFreeMassesOscillateAtSqrtKOverTheReducedMass) {
  ParticleSystem system(VectorX{{1.0, 3.0}});
  State s(2);
  s.x().col(1) = Vec3(1, 1, 1) / std::sqrt(3.0);  // a spring off the axes
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 2, 1, 0}}, 2));
  // mu = 3/4, w = sqrt(k / mu); the other five modes are rigid motions.
  EXPECT_NEAR(largest_frequency(system, s), std::sqrt(2 / 0.75), 1e-14);
}

TEST(StiffnessSpectrum, TwoMassChainHasItsClosedFormFrequencies) {
  // K = [[k1 + k2, -k2], [-k2, k2]] on the axis: det(K - w^2 M) = 0 gives
  // w^2 = (b -+ sqrt(b^2 - 4 m1 m2 k1 k2)) / (2 m1 m2), b = (k1 + k2) m2 + k2 m1.
  const Real k1 = 30, k2 = 5, m1 = 2, m2 = 0.5;
  const Real b = (k1 + k2) * m2 + k2 * m1;
  const Real root = std::sqrt(b * b - 4 * m1 * m2 * k1 * k2);
  const Real slow = std::sqrt((b - root) / (2 * m1 * m2)), fast = std::sqrt((b + root) / (2 * m1 * m2));
  const Chain c = two_mass_chain(k1, k2, m1, m2);
  const VectorX w = linearised_frequencies(c.system, c.state);
  ASSERT_EQ(w.size(), 6);                                         // the pinned anchor is left out
  for (Index i = 0; i < 4; ++i) EXPECT_NEAR(w[i], 0, 1e-6) << i;  // transverse, at rest length
  EXPECT_NEAR(w[4], slow, 1e-13 * slow);
  EXPECT_NEAR(w[5], fast, 1e-13 * fast);
  EXPECT_NEAR(largest_frequency(c.system, c.state), fast, 1e-13 * fast);
  EXPECT_NEAR(largest_frequency(c.system, c.state, 0, SpectrumMethod::lanczos), fast, 1e-12 * fast);
  // Equal springs and masses: w^2 = (k/m) (3 -+ sqrt 5) / 2.
  const Chain equal = two_mass_chain(1, 1, 1, 1);
  EXPECT_NEAR(largest_frequency(equal.system, equal.state), std::sqrt((3 + std::sqrt(5.0)) / 2), 1e-14);
}

TEST(StiffnessSpectrum, StretchedSpringsAddTransverseStiffness) {
  // Stretched to 2 l: the transverse stiffness k (1 - l/r) = k / 2 gives a
  // transverse chain with half the axial eigenvalues.
  const Chain c = two_mass_chain(1, 1, 1, 1, 2);
  const VectorX w = linearised_frequencies(c.system, c.state);
  const Real slow = std::sqrt((3 - std::sqrt(5.0)) / 2), fast = std::sqrt((3 + std::sqrt(5.0)) / 2);
  // Ascending: the slow axial mode lies below the fast transverse pair.
  const Real expected[] = {slow / std::sqrt(2.0), slow / std::sqrt(2.0), slow,
                           fast / std::sqrt(2.0), fast / std::sqrt(2.0), fast};
  for (Index i = 0; i < 6; ++i) EXPECT_NEAR(w[i], expected[i], 1e-14) << i;
}

TEST(StiffnessSpectrum, NoFreeParticleMeansNoFrequency) {
  ParticleSystem system(VectorX{{1.0, 1.0}}, {true, true});
  State s(2);
  s.x().col(1) = Vec3(1, 0, 0);
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 1, 1, 0}}, 2));
  EXPECT_EQ(largest_frequency(system, s), 0);
  EXPECT_EQ(linearised_frequencies(system, s).size(), 0);
}

TEST(StiffnessSpectrum, LanczosAgreesWithTheDenseSolveOnCloths) {
  // The cloth's top eigenvalues cluster (a grid): the hard case for Lanczos.
  for (const char* name : {"cloth", "cloth-stiff"}) {
    const Problem p = make_problem(name, {.cloth_size = 12});
    const Real dense = largest_frequency(p.system, p.initial, p.t0, SpectrumMethod::dense);
    const Real lanczos = largest_frequency(p.system, p.initial, p.t0, SpectrumMethod::lanczos);
    EXPECT_NEAR(lanczos, dense, 1e-10 * dense) << name;
  }
}

// The Gershgorin bound is an upper bound of |lambda| for every eigenvalue,
// hence of the computed w_max, on every built-in problem.
TEST(StiffnessSpectrum, TheFrequencyBoundIsAnUpperBoundOnEveryProblem) {
  for (const auto& e : problem_catalog()) {
    SCOPED_TRACE(std::string(e.name));
    const Problem p = e.make({});
    const Real computed = largest_frequency(p.system, p.initial, p.t0);
    const Real bound = max_frequency_bound(p.system, p.initial, p.t0);
    EXPECT_GE(bound, computed * (1 - 1e-14));
    // Stated frequencies are the computed ones, or bounds of them, where K
    // is elastic only (damping moves it at a state with velocities).
    if (p.max_frequency && !p.system.velocity_dependent()) {
      EXPECT_GE(*p.max_frequency, computed * (1 - 1e-14));
    }
  }
}

}  // namespace
}  // namespace odeval

// A cloth of a few thousand particles is solved by CVODE BDF with the sparse
// KLU solver and with matrix-free SPGMR: neither forms a dense (6N)^2 matrix
// (checked through SolverStatistics::jacobian_storage against the pattern's
// own bound), and the two agree. The default linear solver at this size is KLU.

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace odeval::testing {
namespace {

struct Cloth {
  ParticleSystem system;
  State initial;
  Index springs;
  Real spacing;
};

// side x side particles in the z = 0 plane, spacing l, structural springs
// (horizontal and vertical) and shear springs (both diagonals), damped; the
// two corners of the top row pinned; under gravity along -y.
Cloth cloth(Index side, Real l, Real k, Real nu, Real m) {
  const Index n = side * side;
  auto id = [side](Index i, Index j) { return i * side + j; };
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  pinned[static_cast<std::size_t>(id(0, 0))] = true;
  pinned[static_cast<std::size_t>(id(0, side - 1))] = true;
  ParticleSystem system(VectorX::Constant(n, m), pinned);
  std::vector<Spring> springs;
  const Real diagonal = l * std::sqrt(2.0);
  for (Index i = 0; i < side; ++i) {
    for (Index j = 0; j < side; ++j) {
      if (j + 1 < side) springs.push_back({id(i, j), id(i, j + 1), k, l, nu});
      if (i + 1 < side) springs.push_back({id(i, j), id(i + 1, j), k, l, nu});
      if (i + 1 < side && j + 1 < side) {
        springs.push_back({id(i, j), id(i + 1, j + 1), k, diagonal, nu});
        springs.push_back({id(i, j + 1), id(i + 1, j), k, diagonal, nu});
      }
    }
  }
  const auto count = static_cast<Index>(springs.size());
  system.add(std::make_shared<SpringNetwork>(std::move(springs), n));
  system.add(std::make_shared<UniformGravity>());
  State s(n);
  for (Index i = 0; i < side; ++i) {
    for (Index j = 0; j < side; ++j) s.x().col(id(i, j)) = Vec3(l * static_cast<Real>(j), -l * static_cast<Real>(i), 0);
  }
  return {std::move(system), std::move(s), count, l};
}

TEST(LargeSystem, ClothWithKluAndSpgmrAgreeWithoutADenseMatrix) {
  const Index side = 40;  // 1600 particles, 9600 unknowns
  const Cloth c = cloth(side, 0.025, 50, 0.01, 1e-3);
  const Index n = side * side;
  const std::vector<Real> times{0.01, 0.02, 0.03, 0.04};
  ReferenceOptions options;
  options.relative_tolerance = 1e-9;
  options.absolute_tolerance = 1e-9;
  options.length_scale = c.spacing;
  options.velocity_scale = 1;

  options.linear_solver = "klu";
  const ReferenceSolution klu = make_reference("cvode-bdf", options)->solve(c.system, c.initial, 0, times);
  options.linear_solver = "spgmr";
  const ReferenceSolution spgmr = make_reference("cvode-bdf", options)->solve(c.system, c.initial, 0, times);

  // The pattern of the first-order Jacobian: 3N for d(x')/dv = I, 6N for an
  // explicit diagonal (CVODE adds I in place), and for the free particles'
  // rows 9 entries per (row, column) block of dF/dx and of dF/dv: a diagonal
  // block per particle and two per spring.
  const long dense = 36L * n * n;
  const long pattern_bound = 9L * n + 2L * 9L * (n + 2L * c.springs);
  std::printf("  KLU: %ld nonzeros stored (bound %ld, dense would be %ld); %ld steps, %ld Jacobians\n",
              klu.statistics.jacobian_storage, pattern_bound, dense, klu.statistics.steps,
              klu.statistics.jacobian_evaluations);
  std::printf("  SPGMR: %ld reals stored; %ld steps, %ld Krylov iterations, %ld J v products\n",
              spgmr.statistics.jacobian_storage, spgmr.statistics.steps, spgmr.statistics.linear_iterations,
              spgmr.statistics.jacobian_vector_products);
  EXPECT_GT(klu.statistics.jacobian_storage, 3L * n);
  EXPECT_LE(klu.statistics.jacobian_storage, pattern_bound);
  EXPECT_LT(klu.statistics.jacobian_storage * 100, dense);
  EXPECT_NE(klu.settings.find("KLU"), std::string::npos) << klu.settings;
  EXPECT_GT(klu.statistics.jacobian_evaluations, 0);
  EXPECT_EQ(spgmr.statistics.jacobian_storage, 0);
  EXPECT_NE(spgmr.settings.find("SPGMR"), std::string::npos) << spgmr.settings;
  EXPECT_GT(spgmr.statistics.jacobian_vector_products, 0);

  // Both solve the same ODE to rtol 1e-9. Scales of the falling cloth: its
  // width W and sqrt(g W). CVODE's global error here is ~1e-7 of those
  // (against a run at 1e-12), so two runs agree within 1e-6 unless one of the
  // linear solvers is wrong.
  const Real width = c.spacing * static_cast<Real>(side - 1);
  const ScaledErrors d = max_scaled_difference(klu, spgmr, width, std::sqrt(9.81 * width));
  std::printf("  KLU vs SPGMR: position %.2e W, velocity %.2e sqrt(g W)\n", d.position, d.velocity);
  EXPECT_LE(d.position, 1e-6);
  EXPECT_LE(d.velocity, 1e-6);
  // And the cloth did move (the comparison is not of two copies of the start).
  EXPECT_GT((klu.states.back().x() - c.initial.x()).colwise().norm().maxCoeff(), 0.1 * c.spacing);
  // Pinned corners stay put.
  EXPECT_EQ(klu.states.back().x().col(0), c.initial.x().col(0));
  EXPECT_EQ(spgmr.states.back().x().col(side - 1), c.initial.x().col(side - 1));
}

TEST(LargeSystem, DefaultLinearSolverIsDenseForSmallAndKluForLargeSystems) {
  const std::vector<Real> times{0.002};
  const Cloth small = cloth(4, 0.1, 50, 0.01, 1e-2);
  const ReferenceSolution s = make_reference("cvode-bdf")->solve(small.system, small.initial, 0, times);
  EXPECT_NE(s.settings.find("dense"), std::string::npos) << s.settings;
  EXPECT_EQ(s.statistics.jacobian_storage, 36L * 16 * 16);

  ReferenceOptions loose;
  loose.relative_tolerance = 1e-6;
  loose.absolute_tolerance = 1e-6;
  const Cloth large = cloth(11, 0.1, 50, 0.01, 1e-2);  // 121 particles: above the dense limit of 100
  const ReferenceSolution l = make_reference("cvode-bdf", loose)->solve(large.system, large.initial, 0, times);
  EXPECT_NE(l.settings.find("KLU"), std::string::npos) << l.settings;
}

TEST(LargeSystem, DenseKluAndSpgmrAgreeOnASmallStiffNetwork) {
  std::mt19937_64 rng(7);
  const Index n = 12;
  ParticleSystem system(random_masses(rng, n));
  system.add(std::make_shared<SpringNetwork>(random_springs(rng, n, 30, 0.3), n));
  system.add(std::make_shared<LinearDrag>(0.05));
  const State initial = random_state(rng, n);
  const std::vector<Real> times = output_times(1.0, 20);
  ReferenceOptions options;
  options.relative_tolerance = 1e-11;
  options.absolute_tolerance = 1e-11;
  options.linear_solver = "dense";
  const ReferenceSolution dense = make_reference("cvode-bdf", options)->solve(system, initial, 0, times);
  options.linear_solver = "klu";
  const ReferenceSolution klu = make_reference("cvode-bdf", options)->solve(system, initial, 0, times);
  options.linear_solver = "spgmr";
  const ReferenceSolution spgmr = make_reference("cvode-bdf", options)->solve(system, initial, 0, times);
  const ReferenceSolution rk8 = make_reference("gsl-rk8pd")->solve(system, initial, 0, times);
  // Scales: the largest position and velocity along the trajectory.
  Real L = 0, V = 0;
  for (const State& s : rk8.states) {
    L = std::max(L, s.x().colwise().norm().maxCoeff());
    V = std::max(V, s.v().colwise().norm().maxCoeff());
  }
  // All to ~1e-11 relative; 1e-8 leaves room for error growth over the span.
  for (const ReferenceSolution* s : {&dense, &klu, &spgmr}) {
    const ScaledErrors d = max_scaled_difference(*s, rk8, L, V);
    EXPECT_LE(d.position, 1e-8) << s->settings;
    EXPECT_LE(d.velocity, 1e-8) << s->settings;
  }
  // An exact Newton matrix converges: few nonlinear failures with dense and KLU.
  EXPECT_LE(dense.statistics.nonlinear_failures, dense.statistics.steps / 10);
  EXPECT_LE(klu.statistics.nonlinear_failures, klu.statistics.steps / 10);
}

}  // namespace
}  // namespace odeval::testing

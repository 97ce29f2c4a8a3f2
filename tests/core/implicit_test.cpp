// The implicit integrators: the properties theory gives them on the harmonic
// oscillator, their Newton iteration on nonlinear and indefinite steps, and
// the failure path.
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_euler_linear.hpp>
#include <odeval/core/integrators/implicit_midpoint.hpp>

#include "support/systems.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <cmath>

namespace odeval {
namespace {

using testing::oscillator;

// Midpoint conserves every quadratic invariant, so the oscillator's energy is
// constant up to rounding, even at h w = 3 where explicit methods blow up.
TEST(ImplicitMidpoint, ConservesTheOscillatorsEnergy) {
  for (Real h : {0.01, 0.3, 3.0}) {
    auto osc = oscillator(4, 1, 10, 0.3, 0.4);
    const Real e0 = osc.system.energy(osc.state);
    ImplicitMidpoint im;
    Real worst = 0;
    (void)integrate(osc.system, im, osc.state, 0, h, 2000, [&](std::int64_t, Real, const State& s) {
      worst = std::max(worst, std::abs(osc.system.energy(s) - e0) / e0);
      return true;
    });
    EXPECT_LT(worst, 1e-12) << "h = " << h;
  }
}

// Backward Euler multiplies the oscillator's energy by 1 / (1 + (h w)^2)
// every step: it decreases monotonically, at exactly that rate.
TEST(ImplicitEuler, EnergyDecreasesMonotonicallyOnAnUndampedSpring) {
  const Real k = 4, h = 0.05;  // w = 2
  auto osc = oscillator(k, 1, 10, 0.3, 0.4);
  ImplicitEuler be;
  Real previous = osc.system.energy(osc.state);
  const Real factor = 1 / (1 + h * h * k);
  for (int n = 0; n < 400; ++n) {
    be.step(osc.system, osc.state, n * h, h);
    const Real e = osc.system.energy(osc.state);
    ASSERT_LT(e, previous) << "step " << n;
    EXPECT_NEAR(e / previous, factor, 1e-12) << "step " << n;
    previous = e;
  }
}

// On a linear force Baraff and Witkin's single solve is backward Euler.
TEST(ImplicitEulerLinear, IsBackwardEulerOnALinearSpring) {
  auto a = oscillator(9, 2, 10, 0.3, 0.4, 0.5);
  auto b = a;
  ImplicitEuler be;
  ImplicitEulerLinear bw;
  for (int n = 0; n < 100; ++n) {
    be.step(a.system, a.state, n * 0.1, 0.1);
    bw.step(b.system, b.state, n * 0.1, 0.1);
  }
  EXPECT_LT((a.state.x() - b.state.x()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.state.v() - b.state.v()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(bw.force_evaluations(), 100u);  // one per step
}

// The residual of backward Euler at the computed step, in velocity units.
Real backward_euler_residual(const ParticleSystem& sys, const State& before, const State& after, Real t, Real h) {
  Matrix3X a(3, before.size());
  sys.accelerations(t + h, after.x(), after.v(), a);
  const Real r_v = (after.v() - before.v() - h * a).cwiseAbs().maxCoeff();
  const Real r_x = (after.x() - before.x() - h * after.v()).cwiseAbs().maxCoeff() / h;
  return std::max(r_v, r_x);
}

// A grid of particles on springs compressed to 80% of their rest length:
// the elastic Jacobian then has positive (transverse) eigenvalues and the
// step matrix I - h^2 W K is indefinite at a large step. (Much further, at
// 60-70% and h w > 2, the grid buckles, the step equation has several
// solutions and Newton from dv = 0 may wander: that is a reported failure.)
struct CompressedGrid {
  ParticleSystem system;
  State state;
};

CompressedGrid compressed_grid(int n) {
  const Index count = n * n;
  std::vector<Spring> springs;
  const auto id = [n](int i, int j) { return static_cast<Index>(i * n + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j + 1 < n) springs.push_back({id(i, j), id(i, j + 1), 50, 1, 0.2});
      if (i + 1 < n) springs.push_back({id(i, j), id(i + 1, j), 50, 1, 0.2});
      if (i + 1 < n && j + 1 < n) springs.push_back({id(i, j), id(i + 1, j + 1), 50, std::sqrt(2.0), 0.2});
    }
  }
  std::vector<bool> pinned(static_cast<std::size_t>(count), false);
  pinned[0] = true;
  ParticleSystem sys(VectorX::Constant(count, 0.1), pinned);
  sys.add(std::make_shared<SpringNetwork>(springs, count));
  State s(count);
  std::mt19937_64 rng(7);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Spacing 0.8 of the rest length, a little out of plane so that the
      // transverse modes are excited too.
      s.x().col(id(i, j)) = Vec3(0.8 * j, 0.8 * i, 0) + testing::random_vec(rng, 0.02);
    }
  }
  return {std::move(sys), std::move(s)};
}

class CompressedStep : public ::testing::TestWithParam<int> {};

TEST_P(CompressedStep, ConvergesWhereTheStepMatrixIsIndefinite) {
  auto grid = compressed_grid(GetParam());
  // h w = 0.74 on one spring (w = sqrt(k / m) = 22), but the transverse
  // stiffness of a compressed node sums over its springs: just enough to make
  // the step matrix indefinite (checked below). At h = 0.036 Newton already
  // fails to converge on the 12 x 12 grid: strongly compressed steps are where
  // cloth codes switch to the definite part of the Jacobian.
  const Real h = 0.033;
  {
    // The premise: the symmetric part of M - h^2 K has a negative eigenvalue.
    struct Dense final : JacobianSink {
      Eigen::MatrixXd k;
      void add_position_block(Index r, Index c, const Mat3& b) override { k.block<3, 3>(3 * r, 3 * c) += b; }
      void add_velocity_block(Index, Index, const Mat3&) override {}
    } dense;
    const Index n3 = 3 * grid.state.size();
    dense.k.setZero(n3, n3);
    grid.system.add_jacobian(0, grid.state, dense);
    const Eigen::MatrixXd m = 0.1 * Eigen::MatrixXd::Identity(n3, n3) - h * h * dense.k;
    const Eigen::MatrixXd sym = (m + m.transpose()) / 2;
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().minCoeff(), 0);
  }
  for (auto* integrator : std::initializer_list<NewtonVelocityStep*>{new ImplicitEuler, new ImplicitMidpoint}) {
    std::unique_ptr<NewtonVelocityStep> owner(integrator);
    State s = grid.state;
    const State before = s;
    ASSERT_NO_THROW(integrator->step(grid.system, s, 0, h)) << integrator->traits().name;
    EXPECT_TRUE(s.all_finite());
    EXPECT_LE(integrator->last_iterations(), integrator->options().max_iterations);
    if (integrator->traits().name == std::string_view("implicit-euler")) {
      EXPECT_LT(backward_euler_residual(grid.system, before, s, 0, h), 1e-9);
    }
  }
}

// 6 x 6 = 36 particles take the dense LU; 12 x 12 = 144 the sparse solvers.
INSTANTIATE_TEST_SUITE_P(DenseAndSparse, CompressedStep, ::testing::Values(6, 12));

TEST(NewtonFailure, IsReportedWithTheTimeAndTheUpdate) {
  auto grid = compressed_grid(4);
  ImplicitEuler be(NewtonOptions{1e-12, 1});
  try {
    be.step(grid.system, grid.state, 2.5, 0.2);
    FAIL() << "one Newton iteration cannot converge on a nonlinear step";
  } catch (const StepFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("implicit-euler: step from t = 2.5 (h = 0.2) failed: Newton did not converge in 1 iterations"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("last update"), std::string::npos) << what;
    EXPECT_EQ(e.time(), 2.5);
  }
}

TEST(NewtonFailure, StopsTheDriverAsAResult) {
  auto grid = compressed_grid(4);
  ImplicitEuler be(NewtonOptions{1e-12, 1});
  const IntegrationOutcome out = integrate(grid.system, be, grid.state, 0, 0.2, 10);
  EXPECT_TRUE(out.diverged);
  EXPECT_EQ(out.steps, 0);
  EXPECT_EQ(out.time, 0);
  EXPECT_NE(out.failure.find("Newton did not converge"), std::string::npos) << out.failure;
}

}  // namespace
}  // namespace odeval

// The implicit methods keep their Newton matrix across steps while it serves
// (newton_velocity_step.hpp): the same trajectory to the Newton tolerance as
// with a matrix evaluated at every step, fewer evaluations, and a fresh
// matrix whenever the step, the system or the iteration's progress says so.
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_midpoint.hpp>

#include "support/systems.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace odeval {
namespace {

struct Sheet {
  ParticleSystem system;
  State state;
};

// An n x n sheet of damped structural and shear springs (k = 50, rest
// length 0.1) pinned at one corner, released flat under gravity: it swings
// and stretches, so the force Jacobian changes from step to step.
Sheet hanging_sheet(int n) {
  const Index count = n * n;
  const auto id = [n](int i, int j) { return static_cast<Index>(i * n + j); };
  std::vector<Spring> springs;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j + 1 < n) springs.push_back({id(i, j), id(i, j + 1), 50, 0.1, 0.05});
      if (i + 1 < n) springs.push_back({id(i, j), id(i + 1, j), 50, 0.1, 0.05});
      if (i + 1 < n && j + 1 < n) springs.push_back({id(i, j), id(i + 1, j + 1), 50, 0.1 * std::sqrt(2.0), 0.05});
    }
  }
  std::vector<bool> pinned(static_cast<std::size_t>(count), false);
  pinned[0] = true;
  ParticleSystem system(VectorX::Constant(count, 0.01), pinned);
  system.add(std::make_shared<SpringNetwork>(springs, count));
  system.add(std::make_shared<UniformGravity>());
  State s(count);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) s.x().col(id(i, j)) = Vec3(0.1 * j, 0, 0.1 * i);
  }
  return {std::move(system), std::move(s)};
}

template <class Method>
void expect_the_same_trajectory_with_fewer_matrices() {
  const Sheet sheet = hanging_sheet(6);
  const Real h = 2e-3;  // h w_max ~ 0.5: the iterative solver's range
  const int steps = 200;
  NewtonOptions fresh;
  fresh.reuse_matrix = false;
  Method reusing{NewtonOptions{}};
  Method evaluating{fresh};
  State a = sheet.state;
  State b = sheet.state;
  for (int k = 0; k < steps; ++k) {
    reusing.step(sheet.system, a, k * h, h);
    evaluating.step(sheet.system, b, k * h, h);
  }
  const Real moved = (b.x() - sheet.state.x()).cwiseAbs().maxCoeff();
  ASSERT_GT(moved, 0.05);  // the sheet did swing
  // Each step solves to 1e-12 of the velocity either way: over 200 steps the
  // two trajectories may part by some 1e-10 of the motion, not more.
  EXPECT_LT((a.x() - b.x()).cwiseAbs().maxCoeff(), 1e-9 * moved);
  EXPECT_LT((a.v() - b.v()).cwiseAbs().maxCoeff(), 1e-9 * b.v().cwiseAbs().maxCoeff());
  EXPECT_EQ(evaluating.jacobian_evaluations(), static_cast<std::uint64_t>(steps));
  // At most 20 steps a matrix, and here most steps keep it.
  EXPECT_GE(reusing.jacobian_evaluations(), static_cast<std::uint64_t>(steps / 21));
  EXPECT_LT(reusing.jacobian_evaluations(), static_cast<std::uint64_t>(steps / 4));
}

TEST(NewtonMatrixReuse, BackwardEulerGivesTheSameTrajectoryWithFewerMatrices) {
  expect_the_same_trajectory_with_fewer_matrices<ImplicitEuler>();
}

TEST(NewtonMatrixReuse, MidpointGivesTheSameTrajectoryWithFewerMatrices) {
  expect_the_same_trajectory_with_fewer_matrices<ImplicitMidpoint>();
}

TEST(NewtonMatrixReuse, AnotherStepSizeSystemOrAResetGetsAFreshMatrix) {
  const Sheet sheet = hanging_sheet(4);
  const Sheet other = hanging_sheet(4);
  ImplicitEuler be;
  State s = sheet.state;
  be.step(sheet.system, s, 0, 1e-3);
  be.step(sheet.system, s, 1e-3, 1e-3);
  EXPECT_EQ(be.jacobian_evaluations(), 1u);  // kept
  be.step(sheet.system, s, 2e-3, 2e-3);
  EXPECT_EQ(be.jacobian_evaluations(), 2u);  // another h
  be.step(other.system, s, 4e-3, 2e-3);
  EXPECT_EQ(be.jacobian_evaluations(), 3u);  // another system
  be.step(other.system, s, 6e-3, 2e-3);
  EXPECT_EQ(be.jacobian_evaluations(), 3u);  // kept
  be.reset();
  be.step(other.system, s, 8e-3, 2e-3);
  EXPECT_EQ(be.jacobian_evaluations(), 4u);  // forgotten by reset()
}

// Past the coupling limit every step evaluates its own matrix: there a kept
// matrix's predictor may lead Newton to another root of the step equation.
// The spring of `spring` (k = 1, rest length 10, amplitude 0.5) at h w = 45:
// the midpoint rule conserves its energy exactly on the line.
TEST(NewtonMatrixReuse, AStrongCouplingGetsAFreshMatrixEveryStep) {
  auto osc = testing::oscillator(1, 1, 10, 0.3, 0.4);
  const Real e0 = osc.system.energy(osc.state);
  ImplicitMidpoint im;
  const Real h = 45;
  for (int k = 0; k < 12; ++k) {
    im.step(osc.system, osc.state, k * h, h);
    EXPECT_NEAR(osc.system.energy(osc.state), e0, 1e-9 * e0) << "step " << k;
  }
  EXPECT_EQ(im.jacobian_evaluations(), 12u);
}

// A step whose iteration had to be damped or contracted slowly (a compressed
// grid at h w ~ 20) leaves no matrix for the next step: each step there
// evaluates its own.
TEST(NewtonMatrixReuse, AStepThatNeededFullNewtonLeavesNoMatrix) {
  Sheet sheet = hanging_sheet(4);
  for (Index i = 0; i < sheet.system.size(); ++i) sheet.state.x().col(i) *= 0.7;  // every spring at 70%
  ImplicitEuler be;
  const Real h = 0.05;
  for (int k = 0; k < 3; ++k) {
    const auto before = be.jacobian_evaluations();
    be.step(sheet.system, sheet.state, k * h, h);
    EXPECT_GT(be.last_iterations(), 2) << "step " << k;
    EXPECT_GE(be.jacobian_evaluations(), before + 2) << "step " << k;  // its own and full Newton's
  }
}

}  // namespace
}  // namespace odeval

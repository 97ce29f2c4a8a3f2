// The direct solvers of the implicit steps' Newton matrix
// (integrators/step_matrix.hpp) against a dense LU of the same matrix, built
// here from the forces' Jacobian blocks: the sparse LDL^T where the matrix is
// symmetric after scaling by the masses (the definite part of a spring
// network's Jacobian), the sparse LU where it is not (the exact Jacobian of
// damped springs; a force whose Jacobian is not symmetric).
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrators/step_matrix.hpp>

#include <gtest/gtest.h>

#include "support/systems.hpp"

#include <memory>
#include <random>
#include <string>
#include <vector>

namespace odeval {
namespace {

constexpr Index kParticles = 144;  // past the dense LU's limit
constexpr Real kCv = 0.5;          // the coefficients of D and K in J: a
constexpr Real kCx = 0.5 * 0.5;    // backward Euler step of h = 0.5

// A coupling of particle i to i + 1 with no counterpart from i + 1 to i: a
// Jacobian that is not symmetric, whatever the masses. Only its Jacobian is
// used here.
class OneWayCoupling final : public Force {
 public:
  [[nodiscard]] std::string describe() const override { return "one-way coupling"; }
  void accumulate(const ForceInput& /*in*/, Points /*f*/) const override {}
  [[nodiscard]] Real potential_energy(const ForceInput& /*in*/) const override { return 0; }
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override {
    for (Index i = 0; i + 1 < in.x.cols(); ++i) sink.add_position_block(i, i + 1, 400 * Mat3::Identity());
  }
  [[nodiscard]] Index jacobian_blocks(Index particles) const override { return particles; }
};

// Damped springs between random particles at random places, so that some
// are compressed and some stretched; random masses; three pinned particles.
struct Case {
  ParticleSystem system;
  State state;
};

Case spring_case(bool one_way) {
  std::mt19937_64 rng(20261217);
  std::vector<bool> pinned(static_cast<std::size_t>(kParticles), false);
  pinned[0] = pinned[17] = pinned[kParticles - 1] = true;
  ParticleSystem system(testing::random_masses(rng, kParticles), pinned);
  system.add(std::make_shared<SpringNetwork>(testing::random_springs(rng, kParticles, 400, 0.5), kParticles));
  if (one_way) system.add(std::make_shared<OneWayCoupling>());
  return {std::move(system), testing::random_state(rng, kParticles)};
}

// J = I - W (cv D + cx K), a pinned particle's row the identity, densely.
Eigen::MatrixXd dense_step_matrix(const Case& c, bool definite) {
  struct Dense final : JacobianSink {
    Eigen::MatrixXd j;
    const VectorX* w = nullptr;
    bool definite = false;
    void add_position_block(Index r, Index col, const Mat3& b) override {
      j.block<3, 3>(3 * r, 3 * col) -= (*w)[r] * kCx * b;
    }
    void add_velocity_block(Index r, Index col, const Mat3& b) override {
      j.block<3, 3>(3 * r, 3 * col) -= (*w)[r] * kCv * b;
    }
    [[nodiscard]] bool definite_part() const override { return definite; }
  } dense;
  dense.j = Eigen::MatrixXd::Identity(3 * kParticles, 3 * kParticles);
  dense.w = &c.system.inverse_masses();
  dense.definite = definite;
  c.system.add_jacobian(0, c.state, dense);
  return dense.j;
}

struct Solved {
  std::string method;
  Real coupling;
  Real difference;  // max |y - y_dense| / max |y_dense|
};

// Solves J y = r for two right-hand sides with one assembly; the second
// solve reuses the first one's factors.
Solved solve_both_ways(const Case& c, bool definite) {
  StepMatrix matrix;
  matrix.use_definite_part(definite);
  matrix.assemble(c.system, kCv, kCx, [&](JacobianSink& sink) { c.system.add_jacobian(0, c.state, sink); });
  const Eigen::FullPivLU<Eigen::MatrixXd> dense(dense_step_matrix(c, definite));
  std::mt19937_64 rng(5);
  Real difference = 0;
  for (int k = 0; k < 2; ++k) {
    const Matrix3X r = testing::random_state(rng, kParticles).v();
    Matrix3X y(3, kParticles);
    EXPECT_TRUE(matrix.solve(r, y)) << matrix.why();
    const VectorX expected = dense.solve(r.reshaped());
    difference = std::max(difference, (y.reshaped() - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
  }
  return {matrix.method(), matrix.coupling(), difference};
}

TEST(StepMatrix, FactorsTheDefinitePartOfASpringNetworkAsSymmetric) {
  const Solved s = solve_both_ways(spring_case(false), true);
  ASSERT_GT(s.coupling, StepMatrix::kIterativeCouplingLimit);  // a direct solve
  EXPECT_EQ(s.method, "sparse LDLT");
  EXPECT_LT(s.difference, 1e-10);
}

TEST(StepMatrix, FactorsTheExactJacobianOfDampedSpringsByLU) {
  const Solved s = solve_both_ways(spring_case(false), false);
  ASSERT_GT(s.coupling, StepMatrix::kIterativeCouplingLimit);
  EXPECT_EQ(s.method, "sparse LU");
  EXPECT_LT(s.difference, 1e-10);
}

TEST(StepMatrix, FallsBackToLUWhereTheJacobianIsNotSymmetric) {
  // The LDL^T reads one triangle only: its solve of this matrix fails the
  // backward-error check, and the LU gives the solution.
  const Solved s = solve_both_ways(spring_case(true), true);
  ASSERT_GT(s.coupling, StepMatrix::kIterativeCouplingLimit);
  EXPECT_EQ(s.method, "sparse LU");
  EXPECT_LT(s.difference, 1e-10);
}

}  // namespace
}  // namespace odeval

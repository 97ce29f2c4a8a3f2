// The CVODE references on odeval's contiguous N_Vector and on SUNDIALS'
// serial vector: the same steps, evaluations and states. The
// acceptance bar is step counts within 1% and states within 1e-10; the vector
// is built to round as the serial one does, so the runs are identical, and
// that is what is checked.

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace odeval::testing {
namespace {

struct Case {
  const char* reference;
  const char* linear_solver;
};

void expect_same_run(const ExactProblem& p, const Case& c, Real tolerance, int outputs) {
  ReferenceOptions options;
  options.relative_tolerance = tolerance;
  options.absolute_tolerance = tolerance;
  options.length_scale = p.L;
  options.velocity_scale = p.V;
  options.linear_solver = c.linear_solver;
  const std::vector<Real> times = output_times(p.span, outputs);
  options.vector = "odeval";
  const ReferenceSolution ours = make_reference(c.reference, options)->solve(p.system, p.initial, 0, times);
  options.vector = "sundials-serial";
  const ReferenceSolution serial = make_reference(c.reference, options)->solve(p.system, p.initial, 0, times);

  const ScaledErrors d = max_scaled_difference(ours, serial, p.L, p.V);
  std::printf("  %s %s: %ld / %ld steps, %ld / %ld evaluations, difference %.3g L, %.3g V\n", c.reference,
              c.linear_solver, ours.statistics.steps, serial.statistics.steps, ours.statistics.rhs_evaluations,
              serial.statistics.rhs_evaluations, d.position, d.velocity);
  EXPECT_EQ(ours.statistics.steps, serial.statistics.steps);
  EXPECT_EQ(ours.statistics.rhs_evaluations, serial.statistics.rhs_evaluations);
  EXPECT_EQ(ours.statistics.error_test_failures, serial.statistics.error_test_failures);
  EXPECT_EQ(ours.statistics.nonlinear_iterations, serial.statistics.nonlinear_iterations);
  EXPECT_EQ(ours.statistics.linear_iterations, serial.statistics.linear_iterations);
  ASSERT_EQ(ours.states.size(), serial.states.size());
  for (std::size_t k = 0; k < ours.states.size(); ++k) {
    const VectorX& a = ours.states[k].data();
    const VectorX& b = serial.states[k].data();
    EXPECT_TRUE(a == b) << c.reference << " at output " << k << ": max difference " << (a - b).cwiseAbs().maxCoeff();
  }
  EXPECT_NE(ours.settings.find("odeval N_Vector"), std::string::npos) << ours.settings;
  EXPECT_NE(serial.settings.find("serial N_Vector"), std::string::npos) << serial.settings;
}

TEST(CvodeVector, KeplerEccentricAdamsAndBdfIdenticalOnBothVectors) {
  const ExactProblem p = kepler(0.6, 2);
  expect_same_run(p, {"cvode-adams", ""}, 1e-12, 53);
  expect_same_run(p, {"cvode-bdf", "dense"}, 1e-10, 53);
  expect_same_run(p, {"cvode-bdf", "spgmr"}, 1e-10, 53);
}

// A small damped cloth under gravity (6 x 6, two corners pinned): every
// linear solver of the BDF reference, and Adams.
ExactProblem small_cloth() {
  constexpr Index side = 6;
  const Real l = 0.1;
  const Index n = side * side;
  auto id = [](Index i, Index j) { return i * side + j; };
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  pinned[static_cast<std::size_t>(id(0, 0))] = true;
  pinned[static_cast<std::size_t>(id(0, side - 1))] = true;
  ParticleSystem system(VectorX::Constant(n, 0.01), pinned);
  std::vector<Spring> springs;
  for (Index i = 0; i < side; ++i) {
    for (Index j = 0; j < side; ++j) {
      if (j + 1 < side) springs.push_back({id(i, j), id(i, j + 1), 200, l, 0.05});
      if (i + 1 < side) springs.push_back({id(i, j), id(i + 1, j), 200, l, 0.05});
    }
  }
  system.add(std::make_shared<SpringNetwork>(std::move(springs), n));
  system.add(std::make_shared<UniformGravity>());
  State s(n);
  for (Index i = 0; i < side; ++i) {
    for (Index j = 0; j < side; ++j) s.x().col(id(i, j)) = Vec3(l * static_cast<Real>(j), 0, l * static_cast<Real>(i));
  }
  return {std::move(system), std::move(s), nullptr, 0.3, 0.5, 1};
}

TEST(CvodeVector, SmallClothEveryLinearSolverIdenticalOnBothVectors) {
  const ExactProblem p = small_cloth();
  expect_same_run(p, {"cvode-adams", ""}, 1e-10, 17);
  expect_same_run(p, {"cvode-bdf", "dense"}, 1e-9, 17);
  expect_same_run(p, {"cvode-bdf", "klu"}, 1e-9, 17);
  expect_same_run(p, {"cvode-bdf", "spgmr"}, 1e-9, 17);
}

TEST(CvodeVector, UnknownVectorIsRefused) {
  ReferenceOptions options;
  options.vector = "serial";
  for (const char* name : {"cvode-adams", "cvode-bdf"}) {
    try {
      (void)make_reference(name, options);
      ADD_FAILURE() << name << " accepted vector 'serial'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("odeval, sundials-serial"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW((void)make_reference("gsl-rk8pd", options));  // not a CVODE option: ignored
}

}  // namespace
}  // namespace odeval::testing

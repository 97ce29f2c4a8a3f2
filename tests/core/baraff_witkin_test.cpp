// Which Baraff-Witkin: the linearised backward Euler step with the full force
// Jacobian (implicit-euler-linear-full) against the same step built here from
// a finite-difference Jacobian, and against the definite-part variant
// (implicit-euler-linear), on a small damped net with one compressed spring,
// where the two Jacobians differ.
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/implicit_euler_linear.hpp>
#include <odeval/core/integrators/implicit_euler_linear_full.hpp>

#include "support/systems.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>

namespace odeval {
namespace {

// Four unit masses on the corners of a unit square in the z = 0 plane, its
// four edges and two diagonals as damped springs (k = 1000, nu = 5); the
// edge 0-1 has rest length 1.3, so it starts compressed to 77%.
// Velocities out of the plane too, so that the transverse terms act.
struct Net {
  ParticleSystem system;
  State state;
};

Net compressed_net() {
  const Real k = 1000, nu = 5, diagonal = std::sqrt(2.0);
  const std::vector<Spring> springs = {{0, 1, k, 1.3, nu}, {1, 2, k, 1, nu},        {2, 3, k, 1, nu},
                                       {3, 0, k, 1, nu},   {0, 2, k, diagonal, nu}, {1, 3, k, diagonal, nu}};
  ParticleSystem sys(VectorX::Ones(4), std::vector<bool>(4, false));
  sys.add(std::make_shared<SpringNetwork>(springs, 4));
  State s(4);
  s.x() << 0, 1, 1, 0,  //
      0, 0, 1, 1,       //
      0, 0, 0, 0;
  s.v() << 0.3, -0.1, 0.2, -0.4,  //
      -0.2, 0.4, 0.1, -0.3,       //
      0.1, 0, -0.3, 0.2;
  return {std::move(sys), std::move(s)};
}

// Baraff and Witkin's step (section 4.1 of their paper), in accelerations:
//   (I - h A_v - h^2 A_x) dv = h (a0 + h A_x v0),  v1 = v0 + dv, x1 = x0 + h v1,
// with A_x = da/dx and A_v = da/dv by central differences of the force code:
// nothing of the analytic Jacobian or of the step's linear algebra is used.
State finite_difference_baraff_witkin(const ParticleSystem& sys, const State& s, Real t, Real h) {
  const Index n = s.size(), m = 3 * n;
  const Real e = 1e-6;
  Matrix3X a0(3, n), plus(3, n), minus(3, n);
  sys.accelerations(t, s.x(), s.v(), a0);
  Eigen::MatrixXd ax(m, m), av(m, m);
  for (Index c = 0; c < m; ++c) {
    for (int which = 0; which < 2; ++which) {
      State p = s, q = s;
      (which == 0 ? p.x() : p.v()).reshaped()(c) += e;
      (which == 0 ? q.x() : q.v()).reshaped()(c) -= e;
      sys.accelerations(t, p.x(), p.v(), plus);
      sys.accelerations(t, q.x(), q.v(), minus);
      (which == 0 ? ax : av).col(c) = (plus - minus).reshaped() / (2 * e);
    }
  }
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(m, m) - h * av - h * h * ax;
  const Eigen::VectorXd v0 = s.v().reshaped();
  const Eigen::VectorXd rhs = h * (a0.reshaped() + h * ax * v0);
  const Eigen::VectorXd dv = j.fullPivLu().solve(rhs);
  State out = s;
  out.v().reshaped() += dv;
  out.x() += h * out.v();
  return out;
}

Real max_difference(const Matrix3X& a, const Matrix3X& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(BaraffWitkin, FullJacobianStepIsTheFiniteDifferenceOne) {
  const Net net = compressed_net();
  // The premise: the compressed edge's exact transverse stiffness is
  // negative, where the definite part clamps it.
  ASSERT_LT((net.state.x().col(1) - net.state.x().col(0)).norm(), 1.3);
  const Real h = 0.02;
  State full = net.state, fd = net.state, definite = net.state;
  ImplicitEulerLinearFull bw;
  ImplicitEulerLinear choi_ko;
  for (int k = 0; k < 3; ++k) {
    bw.step(net.system, full, k * h, h);
    choi_ko.step(net.system, definite, k * h, h);
    fd = finite_difference_baraff_witkin(net.system, fd, k * h, h);
  }
  // The difference quotients are good to about e^2 times the third
  // derivatives plus eps |f| / e: 1e-7 in the Jacobian's entries of 1e3,
  // h^2 times that in dv.
  const Real tolerance = 1e-8;
  EXPECT_LT(max_difference(full.v(), fd.v()), tolerance);
  EXPECT_LT(max_difference(full.x(), fd.x()), tolerance);
  // The definite part is another step: in three steps its velocities are
  // off Baraff and Witkin's by centimetres per second (4.4e-2 by an
  // independent computation), a million times the tolerance above.
  EXPECT_GT(max_difference(definite.v(), fd.v()), 1e6 * tolerance);
  EXPECT_EQ(bw.force_evaluations(), 3u);  // one per step, as the definite variant
  EXPECT_EQ(bw.jacobian_evaluations(), 3u);
}

// Stretched and undamped, the definite part is the full Jacobian, so the two
// variants take the same steps: the difference above is that part alone. A
// mass hanging on a spring (static stretch m g / k = 2.2 rest lengths),
// swinging a little sideways so that the transverse stiffness acts.
TEST(BaraffWitkin, TheVariantsAgreeWhereTheJacobianIsDefinite) {
  VectorX mass(2);
  mass << 1, 2;
  ParticleSystem sys(mass, {true, false});
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 9, 1, 0}}, 2));
  sys.add(std::make_shared<UniformGravity>(Vec3(0, -9.81, 0)));
  State a(2);
  a.x().col(1) = Vec3(0.1, -3.5, 0);
  a.v().col(1) = Vec3(0.2, 0.3, -0.1);
  State b = a;
  ImplicitEulerLinear choi_ko;
  ImplicitEulerLinearFull bw;
  for (int k = 0; k < 20; ++k) {
    choi_ko.step(sys, a, k * 0.1, 0.1);
    bw.step(sys, b, k * 0.1, 0.1);
    ASSERT_GT((a.x().col(1) - a.x().col(0)).norm(), 1) << "the spring must stay stretched, step " << k;
  }
  EXPECT_LT(max_difference(a.v(), b.v()), 1e-12);
  EXPECT_LT(max_difference(a.x(), b.x()), 1e-12);
}

TEST(BaraffWitkin, TheCatalogSaysWhichJacobianEachVariantUses) {
  for (const auto& e : integrator_catalog()) {
    if (e.name == "implicit-euler-linear") {
      EXPECT_NE(e.summary.find("definite part"), std::string_view::npos);
    }
    if (e.name == "implicit-euler-linear-full") {
      EXPECT_NE(e.summary.find("full df/dx"), std::string_view::npos);
    }
  }
  EXPECT_EQ(make_integrator("implicit-euler-linear-full")->traits().name, "implicit-euler-linear-full");
}

}  // namespace
}  // namespace odeval

// XPBD (xpbd.hpp) against its theory (docs/xpbd.md): backward Euler where its
// solve converges, order 1, reproducible, and its parameters.
#include "support/systems.hpp"

#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/xpbd.hpp>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {
namespace {

Real max_difference(const State& a, const State& b) { return (a.data() - b.data()).cwiseAbs().maxCoeff(); }

// The built-in `spring` problem built from core types: particle 0 the pinned
// anchor at the origin, particle 1 of unit mass on a spring of k = 1 and
// rest length 10 along x, 0.3 from rest, moving at 0.4 along the spring. The
// constraint |x_1 - x_0| - 10 = x_1 - 10 is linear along the motion.
testing::Oscillator spring_problem(Real damping) { return testing::oscillator(1, 1, 10, 0.3, 0.4, damping); }

// One Gauss-Seidel sweep solves a linear constraint exactly, so every
// iteration count is backward Euler here. The two differ by rounding only:
// the positions by a few ulp of |x| = 10 a step, and xpbd's velocity
// (x' - x) / h by a few ulp of |x| / h; over 100 steps of a contracting map
// that stays below 1e-12 in x and 1e-11 in v (h >= 0.1).
TEST(Xpbd, IsBackwardEulerOnTheSpringProblem) {
  for (const char* name : {"xpbd", "xpbd:iterations=1"}) {
    for (Real damping : {0.0, 0.2}) {
      for (Real h : {0.1, 2.0}) {
        testing::Oscillator a = spring_problem(damping), b = spring_problem(damping);
        auto xpbd = make_integrator(name);
        ImplicitEuler backward;
        integrate(a.system, *xpbd, a.state, 0, h, 100);
        integrate(b.system, backward, b.state, 0, h, 100);
        EXPECT_LT((a.state.x() - b.state.x()).cwiseAbs().maxCoeff(), 1e-12) << name << " nu " << damping << " h " << h;
        EXPECT_LT((a.state.v() - b.state.v()).cwiseAbs().maxCoeff(), 1e-11) << name << " nu " << damping << " h " << h;
        // Not a trivial agreement: the motion is far from rest and from
        // where it started.
        EXPECT_GT(std::abs(a.state.x()(0, 1) - 10.3), 1e-2);
      }
    }
  }
}

// Two free particles (masses 1 and 3) at rest on one undamped spring
// (k = 10, rest length 1) stretched to 1.5 along n = (0.6, 0.8, 0); one step
// of h = 0.2, one sweep. By hand: alpha~ = 1 / (k h^2) = 2.5, C = 0.5,
// dlambda = -C / (w_i + w_j + alpha~) = -3/23, so x_i' = (3/23) n,
// x_j' = (1.5 - 1/23) n = (67/46) n, and v = dx / h: (15/23) n and
// -(5/23) n (momentum stays zero).
TEST(Xpbd, OneProjectionOfOneSpringIsTheHandComputation) {
  VectorX mass(2);
  mass << 1, 3;
  ParticleSystem system(mass, {false, false});
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 10, 1, 0}}, 2));
  const Vec3 n(0.6, 0.8, 0);
  State s(2);
  s.x().col(1) = 1.5 * n;
  auto xpbd = make_integrator("xpbd:substeps=1,iterations=1");
  xpbd->step(system, s, 0, 0.2);
  constexpr Real kTight = 4e-16;
  EXPECT_LT((s.x().col(0) - (3.0 / 23) * n).cwiseAbs().maxCoeff(), kTight);
  EXPECT_LT((s.x().col(1) - (67.0 / 46) * n).cwiseAbs().maxCoeff(), kTight);
  EXPECT_LT((s.v().col(0) - (15.0 / 23) * n).cwiseAbs().maxCoeff(), 4 * kTight);
  EXPECT_LT((s.v().col(1) + (5.0 / 23) * n).cwiseAbs().maxCoeff(), 4 * kTight);
}

// Compliance 0 is PBD: dlambda = -C / (w_i + w_j), the constraint met
// exactly. A spring of k = 1e300 has alpha~ = 2.5e-299, below the ulp of
// w_i + w_j: the step computes (-a C) / (a (w_i + w_j) + 1) with a = 1 /
// alpha~, which differs from -C / (w_i + w_j) only by the roundings of the
// two products (a couple of ulp), not by the compliance. Same two particles
// as above: PBD puts them at (3/8) n and (11/8) n, one rest length apart.
TEST(Xpbd, ZeroComplianceIsPbdsProjection) {
  VectorX mass(2);
  mass << 1, 3;
  ParticleSystem system(mass, {false, false});
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 1e300, 1, 0}}, 2));
  const Vec3 n(0.6, 0.8, 0);
  State s(2);
  s.x().col(1) = 1.5 * n;
  auto xpbd = make_integrator("xpbd:substeps=1,iterations=1");
  xpbd->step(system, s, 0, 0.2);
  constexpr Real kUlps = 8e-16;
  EXPECT_LT((s.x().col(0) - 0.375 * n).cwiseAbs().maxCoeff(), kUlps);
  EXPECT_LT((s.x().col(1) - 1.375 * n).cwiseAbs().maxCoeff(), kUlps);
  EXPECT_NEAR((s.x().col(1) - s.x().col(0)).norm(), 1, kUlps);
}

// A collinear chain from a pinned anchor, its ends moving along it: the
// constraints are linear, and ten sweeps at a k h^2 W = 0.002 converge to
// rounding, so xpbd is backward Euler to implicit-euler's Newton tolerance.
// Without the accumulated lambda in the update, the sweeps after the first
// would pull each spring on towards its rest length (the rigid constraint):
// 0.30 from backward Euler in velocity after one step (computed
// independently), not 1e-12.
TEST(Xpbd, ConvergedSweepsAreBackwardEulerOnALinearChain) {
  ParticleSystem sys(VectorX::Constant(4, 1.0), {true, false, false, false});
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 10, 1, 0.3}, {1, 2, 10, 1, 0.3}, {2, 3, 10, 1, 0}},
                                          4));
  State s(4);
  s.x().col(1) = Vec3(1.1, 0, 0);
  s.x().col(2) = Vec3(1.9, 0, 0);
  s.x().col(3) = Vec3(3.05, 0, 0);
  s.v().col(3) = Vec3(0.5, 0, 0);
  State a = s, b = s;
  auto xpbd = make_integrator("xpbd");
  ImplicitEuler backward;
  integrate(sys, *xpbd, a, 0, 0.01, 50);
  integrate(sys, backward, b, 0, 0.01, 50);
  EXPECT_LT(max_difference(a, b), 1e-12);
  EXPECT_GT((a.x() - s.x()).cwiseAbs().maxCoeff(), 1e-2);  // it moved
}

// Not collinear, the springs turn during the solve, and the converged step
// is backward Euler only to O(h^3) in v: each sweep moves the ends along the
// gradient where it applies its increment, not along the final one. One
// step's velocity difference from implicit-euler falls by 2^3 with h (7.85
// from h = 0.02 to 0.01, computed independently); a method that were
// backward Euler would give rounding, one off by O(h^2) a ratio of 4.
TEST(Xpbd, ConvergedSweepsAreBackwardEulerToThirdOrderWhereSpringsTurn) {
  ParticleSystem sys(VectorX::Constant(4, 1.0), {true, false, false, false});
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 10, 1, 0.3}, {1, 2, 10, 1, 0.3}, {2, 3, 10, 1, 0}},
                                          4));
  State s(4);
  s.x().col(1) = Vec3(1.1, 0.2, 0);
  s.x().col(2) = Vec3(1.8, 0.9, 0.3);
  s.x().col(3) = Vec3(2.9, 0.6, -0.2);
  s.v().col(3) = Vec3(0, 0.5, 0.5);
  auto difference = [&](Real h) {
    State a = s, b = s;
    auto xpbd = make_integrator("xpbd:iterations=200");
    ImplicitEuler backward;
    xpbd->step(sys, a, 0, h);
    backward.step(sys, b, 0, h);
    return (a.v() - b.v()).cwiseAbs().maxCoeff();
  };
  const Real ratio = difference(0.02) / difference(0.01);
  EXPECT_GT(ratio, 7);
  EXPECT_LT(ratio, 9);
}

// m z'' = -k z - nu z' + m g for the stretch z of a spring hanging from a
// pinned anchor, against its closed form: gravity is an external force, the
// damping the constraint's. Backward Euler's errors at T = 2 for 200 and 400
// steps (h w = 0.02, 0.01) are in the ratio 1.976 (computed independently
// of this code); order 1 gives 2 as h -> 0.
TEST(Xpbd, IsFirstOrderOnAHangingDampedSpring) {
  const Real k = 4, nu = 0.4, g = 9.81, rest = 1, T = 2;
  const Real w = std::sqrt(k), zeta = nu / (2 * w), wd = w * std::sqrt(1 - zeta * zeta);
  const Real xi0 = 0.3, v0 = 0.4, z_eq = g / k;
  const Real xi_T = std::exp(-zeta * w * T) * (xi0 * std::cos(wd * T) + (v0 + zeta * w * xi0) / wd * std::sin(wd * T));
  auto error = [&](std::int64_t steps) {
    ParticleSystem sys(VectorX::Ones(2), {true, false});
    sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k, rest, nu}}, 2));
    sys.add(std::make_shared<UniformGravity>(Vec3(0, -g, 0)));
    State s(2);
    s.x().col(1) = Vec3(0, -(rest + z_eq + xi0), 0);
    s.v().col(1) = Vec3(0, -v0, 0);
    auto xpbd = make_integrator("xpbd");
    integrate(sys, *xpbd, s, 0, T / static_cast<Real>(steps), steps);
    return std::abs(-s.x()(1, 1) - (rest + z_eq + xi_T));
  };
  const Real ratio = error(200) / error(400);
  EXPECT_GT(ratio, 1.9);
  EXPECT_LT(ratio, 2.1);
}

// Two free unit masses in a 1-D chain from a pinned anchor (springs k = 4,
// rest 1), released from rest, against the modal closed form. With one sweep
// the solve is not converged, yet the error of the sweep is O(h^4) a step and
// the order stays 1: the ratios for 100 and 200 steps to T = 1 are 1.970 for
// one sweep (independently computed).
TEST(Xpbd, IsFirstOrderOnAChainWithOneSweep) {
  const Real k = 4, T = 1;
  Eigen::Matrix2d K;
  K << 2 * k, -k, -k, k;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> modes(K);
  const Eigen::Vector2d xi0(0.1, -0.05);
  const Eigen::Vector2d xi_T = modes.eigenvectors() *
                               (modes.eigenvalues().cwiseSqrt() * T).array().cos().matrix().asDiagonal() *
                               modes.eigenvectors().transpose() * xi0;
  for (const char* name : {"xpbd:iterations=1", "xpbd"}) {
    auto error = [&](std::int64_t steps) {
      ParticleSystem sys(VectorX::Ones(3), {true, false, false});
      sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k, 1, 0}, {1, 2, k, 1, 0}}, 3));
      State s(3);
      s.x().col(1) = Vec3(1 + xi0[0], 0, 0);
      s.x().col(2) = Vec3(2 + xi0[1], 0, 0);
      auto xpbd = make_integrator(name);
      integrate(sys, *xpbd, s, 0, T / static_cast<Real>(steps), steps);
      return std::max(std::abs(s.x()(0, 1) - 1 - xi_T[0]), std::abs(s.x()(0, 2) - 2 - xi_T[1]));
    };
    const Real ratio = error(100) / error(200);
    EXPECT_GT(ratio, 1.9) << name;
    EXPECT_LT(ratio, 2.1) << name;
  }
}

// Without springs the prediction is the whole substep: x' = x + h v + h^2 a,
// v' = (x' - x) / h = v + h a, symplectic Euler (velocity first) to rounding.
TEST(Xpbd, IsSymplecticEulerWithoutSprings) {
  ParticleSystem sys(VectorX::Constant(2, 2.0));
  sys.add(std::make_shared<UniformGravity>());
  sys.add(std::make_shared<LinearDrag>(0.7));
  State s(2);
  s.x().col(0) = Vec3(1, 2, 3);
  s.v().col(0) = Vec3(3, 5, -1);
  s.v().col(1) = Vec3(-2, 0, 1);
  State a = s, b = s;
  auto xpbd = make_integrator("xpbd");
  auto euler = make_integrator("symplectic-euler");
  integrate(sys, *xpbd, a, 0, 0.01, 100);
  integrate(sys, *euler, b, 0, 0.01, 100);
  EXPECT_LT(max_difference(a, b), 1e-11);
  EXPECT_GT((a.x() - s.x()).norm(), 1);
}

// A cloth-like grid: structural, shear and bending springs, damped, under
// gravity, its top row pinned.
struct Grid {
  ParticleSystem system;
  State state;
  std::shared_ptr<const GridSprings> springs;
};

Grid grid(Index nx, Index ny) {
  const Index n = nx * ny;
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  State s(n);
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      s.x().col(j * nx + i) = Vec3(0.1 * static_cast<Real>(i), 0, -0.1 * static_cast<Real>(j));
      if (j == 0) pinned[static_cast<std::size_t>(i)] = true;
    }
  }
  ParticleSystem sys(VectorX::Constant(n, 0.01), pinned);
  const std::vector<GridSpringFamily> families = {{1, 0, 500, 0.05},  {0, 1, 500, 0.05}, {1, 1, 100, 0.01},
                                                  {-1, 1, 100, 0.01}, {2, 0, 20},        {0, 2, 20}};
  auto springs = std::make_shared<const GridSprings>(nx, ny, families, s.x());
  sys.add(springs);
  sys.add(std::make_shared<UniformGravity>());
  s.v().col(n - 1) = Vec3(0, 1, 0);
  return {std::move(sys), std::move(s), springs};
}

TEST(Xpbd, IsReproducibleBitForBitAndIndependentOfTheSpringKernel) {
  Grid g = grid(6, 5);
  // The same springs as an edge list, in the grid's order: xpbd sweeps them
  // in the same order, so it gives the same bits (the two forces' kernels
  // sum their force in different orders, the sweep never calls them).
  ParticleSystem edges(g.system.masses(), [&] {
    std::vector<bool> p;
    for (Index i = 0; i < g.system.size(); ++i) p.push_back(g.system.pinned(i));
    return p;
  }());
  edges.add(std::make_shared<SpringNetwork>(g.springs->edges(), g.system.size()));
  edges.add(std::make_shared<UniformGravity>());
  for (const char* name : {"xpbd", "xpbd:substeps=4,iterations=2"}) {
    State a = g.state, b = g.state, c = g.state;
    auto first = make_integrator(name);
    integrate(g.system, *first, a, 0, 1.0 / 60, 30);
    auto second = make_integrator(name);
    integrate(g.system, *second, b, 0, 1.0 / 60, 30);
    auto third = make_integrator(name);
    integrate(edges, *third, c, 0, 1.0 / 60, 30);
    EXPECT_EQ(a.data(), b.data()) << name;
    EXPECT_EQ(a.data(), c.data()) << name;
    EXPECT_TRUE(a.all_finite()) << name;
    EXPECT_GT((a.x() - g.state.x()).cwiseAbs().maxCoeff(), 1e-2) << name;
  }
}

TEST(Xpbd, KeepsPinnedParticlesExactlyInPlace) {
  Grid g = grid(5, 4);
  g.state.v().col(0) = Vec3(1, 1, 1);  // a pinned particle's velocity, held at zero
  const State start = g.state;
  for (const char* name : {"xpbd", "xpbd:substeps=3,iterations=2"}) {
    State s = start;
    auto xpbd = make_integrator(name);
    integrate(g.system, *xpbd, s, 0, 1.0 / 60, 20);
    for (Index i = 0; i < 5; ++i) {
      EXPECT_EQ(s.x().col(i), start.x().col(i)) << name << " particle " << i;
      EXPECT_EQ(s.v().col(i), Vec3::Zero()) << name << " particle " << i;
    }
    EXPECT_GT((s.x().col(19) - start.x().col(19)).norm(), 1e-2) << name;
  }
}

// Substeps are steps of h / substeps (lambda restarts at each), so one step
// with 8 substeps is 8 steps of h / 8, bit for bit; and the iteration count
// changes the result where the solve is not converged.
TEST(Xpbd, ParametersAreTheMethodsSubstepsAndSweeps) {
  Grid g = grid(4, 4);
  State a = g.state, b = g.state, c = g.state;
  auto substepped = make_integrator("xpbd:substeps=8,iterations=3");
  auto plain = make_integrator("xpbd:iterations=3");
  integrate(g.system, *substepped, a, 0, 0.04, 5);
  integrate(g.system, *plain, b, 0, 0.005, 40);
  EXPECT_EQ(a.data(), b.data());
  auto more = make_integrator("xpbd:iterations=4");
  integrate(g.system, *more, c, 0, 0.005, 40);
  EXPECT_GT(max_difference(b, c), 1e-6);
}

TEST(Xpbd, NamesItselfCanonically) {
  EXPECT_EQ(make_integrator("xpbd")->traits().name, "xpbd");
  EXPECT_EQ(make_integrator("xpbd:substeps=1,iterations=10")->traits().name, "xpbd");
  EXPECT_EQ(make_integrator("xpbd:substeps=8,iterations=1")->traits().name, "xpbd:substeps=8,iterations=1");
  EXPECT_EQ(make_integrator("xpbd:iterations=1,substeps=8")->traits().name, "xpbd:substeps=8,iterations=1");
  EXPECT_EQ(make_integrator("xpbd:iterations=3")->traits().name, "xpbd:substeps=1,iterations=3");
  const ResolvedIntegrator r = resolve_integrator("xpbd:iterations=2,substeps=5");
  EXPECT_EQ(r.name, "xpbd:substeps=5,iterations=2");
  ASSERT_TRUE(r.make_float && r.make_long_double);
  EXPECT_EQ(r.make_float()->traits().name, r.name);
  EXPECT_EQ(r.make_long_double()->traits().name, r.name);
  const std::unique_ptr<Integrator> made = r.make();
  const auto* xpbd = dynamic_cast<const Xpbd*>(made.get());
  ASSERT_NE(xpbd, nullptr);
  EXPECT_EQ(xpbd->substeps(), 5);
  EXPECT_EQ(xpbd->iterations(), 2);
  EXPECT_EQ(resolve_integrator("rk4").name, "rk4");
  EXPECT_EQ(resolve_integrator("xpbd").name, "xpbd");
}

TEST(Xpbd, RejectsBadParametersNamingTheInputAndTheKeys) {
  for (const char* bad :
       {"xpbd:", "xpbd:substeps", "xpbd:substeps=", "xpbd:substeps=0", "xpbd:iterations=-2", "xpbd:substeps=2.5",
        "xpbd:substeps=x", "xpbd:substeps=+3", "xpbd:substeps=99999999999", "xpbd:steps=2",
        "xpbd:substeps=2,substeps=3", "xpbd:substeps=2,", "xpbd:substeps=2;iterations=3"}) {
    try {
      (void)make_integrator(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("substeps (default 1), iterations (default 10)"), std::string::npos) << what;
    }
  }
  try {
    (void)make_integrator("rk4:substeps=2");
    ADD_FAILURE() << "parameters accepted by rk4";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "integrator 'rk4:substeps=2': rk4 takes no parameters");
  }
  EXPECT_THROW((void)make_integrator("xpbdx:substeps=2"), std::invalid_argument);
  EXPECT_THROW(Xpbd(0, 1), std::invalid_argument);
  EXPECT_THROW(Xpbd(1, 0), std::invalid_argument);
}

// The cost it reports: the external forces once a substep (what the system
// sees), and substeps (1 + iterations) force evaluations in all.
TEST(Xpbd, CountsItsWorkAsForceEvaluations) {
  ParticleSystem sys(VectorX::Ones(2), {true, false});
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 5, 1, 0}}, 2));
  auto gravity = std::make_shared<UniformGravity>();
  sys.add(gravity);
  State s(2);
  s.x().col(1) = Vec3(1.2, 0, 0);
  auto xpbd = make_integrator("xpbd:substeps=3,iterations=4");
  for (int k = 0; k < 5; ++k) xpbd->step(sys, s, 0.01 * k, 0.01);
  EXPECT_EQ(xpbd->force_evaluations(), 5u * 3u * (1u + 4u));
}

// The float and long double versions take the same steps to their rounding.
TEST(Xpbd, FloatAndLongDoubleVersionsAgree) {
  const ResolvedIntegrator r = resolve_integrator("xpbd:substeps=2,iterations=5");
  BasicParticleSystem<long double> sys(BasicParticleSystem<long double>::VectorX::Ones(2), {true, false});
  sys.add(std::make_shared<BasicSpringNetwork<long double>>(
      std::vector<BasicSpring<long double>>{{0, 1, 4.0L, 1.0L, 0.1L}}, 2));
  BasicState<long double> s(2);
  s.x().col(1) = Shapes<long double>::Vec3(1.3L, 0.2L, 0);
  BasicParticleSystem<float> sysf(BasicParticleSystem<float>::VectorX::Ones(2), {true, false});
  sysf.add(std::make_shared<BasicSpringNetwork<float>>(std::vector<BasicSpring<float>>{{0, 1, 4.0f, 1.0f, 0.1f}}, 2));
  BasicState<float> sf(2);
  sf.x().col(1) = Shapes<float>::Vec3(1.3f, 0.2f, 0);
  auto ld = r.make_long_double();
  auto f = r.make_float();
  integrate(sys, *ld, s, 0, 0.01, 100);
  integrate(sysf, *f, sf, 0, 0.01, 100);
  EXPECT_LT((s.x().template cast<double>() - sf.x().template cast<double>()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GT(std::abs(static_cast<double>(s.x()(0, 1)) - 1.3), 1e-2);
}

// What xpbd takes as constraints: the spring forces list their springs in
// their own order (a grid in the order of edges()); other forces none.
TEST(Xpbd, SpringForcesListTheirSprings) {
  Grid g = grid(4, 3);
  std::vector<Spring> listed;
  EXPECT_TRUE(g.springs->append_springs(listed));
  const std::vector<Spring> edges = g.springs->edges();
  ASSERT_EQ(listed.size(), edges.size());
  for (std::size_t c = 0; c < edges.size(); ++c) {
    EXPECT_EQ(listed[c].i, edges[c].i);
    EXPECT_EQ(listed[c].j, edges[c].j);
    EXPECT_EQ(listed[c].rest_length, edges[c].rest_length);
    EXPECT_EQ(listed[c].stiffness, edges[c].stiffness);
    EXPECT_EQ(listed[c].damping, edges[c].damping);
  }
  const SpringNetwork network(std::vector<Spring>{{0, 1, 3, 1, 0.5}, {1, 2, 4, 2, 0}}, 3);
  EXPECT_TRUE(network.append_springs(listed));  // appends after the grid's
  ASSERT_EQ(listed.size(), edges.size() + 2);
  EXPECT_EQ(listed[edges.size() + 1].j, 2);
  EXPECT_EQ(listed[edges.size() + 1].rest_length, 2);
  EXPECT_FALSE(UniformGravity().append_springs(listed));
  EXPECT_FALSE(LinearDrag(0.1).append_springs(listed));
  EXPECT_FALSE(Gravitation(1.0, 0.1).append_springs(listed));
  EXPECT_EQ(listed.size(), edges.size() + 2);
}

}  // namespace
}  // namespace odeval

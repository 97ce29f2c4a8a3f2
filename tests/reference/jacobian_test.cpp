// The first-order Jacobian the implicit references assemble (library-private
// jacobian.hpp) against central differences of ParticleSystem::derivative:
// layout, M^-1 scaling and the zero rows of pinned particles.

#include "jacobian.hpp"

#include "support/systems.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace odeval::testing {
namespace {

Eigen::MatrixXd assembled(const ParticleSystem& system, const State& s) {
  const Index dim = 6 * system.size();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(dim, dim);
  detail::for_each_jacobian_entry(system, 0, s, [&](Index r, Index c, Real v) { J(r, c) += v; });
  return J;
}

Eigen::MatrixXd differenced(const ParticleSystem& system, const State& s) {
  const Index dim = 6 * system.size();
  Eigen::MatrixXd J(dim, dim);
  State plus = s, minus = s, fp, fm;
  for (Index c = 0; c < dim; ++c) {
    const Real h = 1e-6 * std::max(Real{1}, std::abs(s.data()[c]));
    plus.data()[c] += h;
    minus.data()[c] -= h;
    system.derivative(0, plus, fp);
    system.derivative(0, minus, fm);
    J.col(c) = (fp.data() - fm.data()) / (2 * h);
    plus.data()[c] = s.data()[c];
    minus.data()[c] = s.data()[c];
  }
  return J;
}

TEST(FirstOrderJacobian, MatchesFiniteDifferencesWithPinnedParticles) {
  std::mt19937_64 rng(3);
  const Index n = 7;
  std::vector<bool> pinned(static_cast<std::size_t>(n), false);
  pinned[2] = true;
  pinned[5] = true;
  ParticleSystem system(random_masses(rng, n), pinned);
  system.add(std::make_shared<SpringNetwork>(random_springs(rng, n, 15, 0.4), n));
  system.add(std::make_shared<LinearDrag>(0.3));
  system.add(std::make_shared<Gravitation>(1.0, 0.1));
  system.add(std::make_shared<UniformGravity>());
  State s = random_state(rng, n);
  system.hold_pinned(s);
  const Eigen::MatrixXd A = assembled(system, s);
  const Eigen::MatrixXd D = differenced(system, s);
  // Central differences with h = 1e-6: truncation ~ h^2 f''' ~ 1e-11 times the
  // force's third-derivative scale; 1e-6 of the Jacobian's size is far above that
  // and far below any layout or scaling mistake (entries are O(1) to O(10)).
  EXPECT_LE((A - D).cwiseAbs().maxCoeff(), 1e-6 * A.cwiseAbs().maxCoeff());
  // Pinned rows of d(v')/d. are exactly zero; d(x')/dv = I everywhere.
  for (const Index p : {Index{2}, Index{5}}) {
    EXPECT_EQ(A.middleRows(3 * n + 3 * p, 3).cwiseAbs().maxCoeff(), 0);
  }
  EXPECT_EQ(A.topRightCorner(3 * n, 3 * n), Eigen::MatrixXd::Identity(3 * n, 3 * n));
  EXPECT_EQ(A.topLeftCorner(3 * n, 3 * n).cwiseAbs().maxCoeff(), 0);
}

}  // namespace
}  // namespace odeval::testing

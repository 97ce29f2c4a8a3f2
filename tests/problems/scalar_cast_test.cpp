// Every built-in problem's forces evaluated in long double (scalar_cast, as
// the extended reference evaluates them) are the core's forces in double to
// rounding: on each particle, within 1e-13 of the sum of the magnitudes of
// the terms acting on it (a spring's k r and nu |v_j - v_i|, m |g|,
// G m_i m_j / r^2, c |v|), the scale of the double evaluation's rounding. A
// stiff spring at rest has k (r - l) = 0 but rounds at k eps r: the net
// force is no scale for it. The cloths' stencil kernel becomes an edge list
// there, which sums each particle's springs in another order: the same
// forces to rounding, not bit for bit.
#include <odeval/core/forces/driven.hpp>
#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <random>

namespace odeval {
namespace {

// The initial state moved by up to 1e-3 of the scales: springs stretch,
// dampers and drag see a velocity, every force term is non-zero.
State perturbed(const Problem& p, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1e-3, 1e-3);
  State s = p.initial;
  for (Index i = 0; i < s.size(); ++i) {
    if (p.system.pinned(i)) continue;
    for (int c = 0; c < 3; ++c) {
      s.x()(c, i) += u(rng) * p.scales.length;
      s.v()(c, i) += u(rng) * p.scales.velocity;
    }
  }
  return s;
}

// Per particle, the sum of the magnitudes of the force terms on it, over m.
VectorX term_scale(const ParticleSystem& system, const State& s) {
  VectorX scale = VectorX::Zero(s.size());
  const auto add_spring = [&](const Spring& e) {
    const Real term =
        e.stiffness * (s.x().col(e.j) - s.x().col(e.i)).norm() + e.damping * (s.v().col(e.j) - s.v().col(e.i)).norm();
    scale[e.i] += term;
    scale[e.j] += term;
  };
  for (const auto& f : system.forces()) {
    if (const auto* n = dynamic_cast<const SpringNetwork*>(f.get())) {
      for (const Spring& e : n->springs()) add_spring(e);
    } else if (const auto* g = dynamic_cast<const GridSprings*>(f.get())) {
      for (const Spring& e : g->edges()) add_spring(e);
    } else if (const auto* u = dynamic_cast<const UniformGravity*>(f.get())) {
      scale += u->g().norm() * system.masses();
    } else if (const auto* d = dynamic_cast<const LinearDrag*>(f.get())) {
      scale += d->coefficient() * s.v().colwise().norm().transpose();
    } else if (const auto* d = dynamic_cast<const DrivenForce*>(f.get())) {
      for (Index i : d->driven()) scale[i] += d->amplitude().norm();
    } else if (const auto* n = dynamic_cast<const Gravitation*>(f.get())) {
      for (Index i = 0; i < s.size(); ++i) {
        for (Index j = 0; j < s.size(); ++j) {
          if (i != j)
            scale[i] += n->G() * system.masses()[i] * system.masses()[j] / (s.x().col(j) - s.x().col(i)).squaredNorm();
        }
      }
    } else {
      ADD_FAILURE() << "no scale for " << f->describe();
    }
  }
  return scale.cwiseQuotient(system.masses());
}

TEST(ScalarCast, TheForcesInLongDoubleAreTheCoresToRounding) {
  for (const ProblemEntry& entry : problem_catalog()) {
    SCOPED_TRACE(std::string(entry.name));
    const Problem p = entry.make({});
    const BasicParticleSystem<long double> extended = scalar_cast<long double>(p.system);
    for (const State& s : {p.initial, perturbed(p, 7)}) {
      Matrix3X a(3, s.size());
      p.system.accelerations(0.3, s.x(), s.v(), a);
      const BasicState<long double> sl = scalar_cast<long double>(s);
      Shapes<long double>::Matrix3X al(3, s.size());
      extended.accelerations(0.3L, sl.x(), sl.v(), al);
      const VectorX scale = term_scale(p.system, s);
      for (Index i = 0; i < s.size(); ++i) {
        if (p.system.pinned(i)) continue;
        const Real worst = (al.col(i).cast<Real>() - a.col(i)).cwiseAbs().maxCoeff();
        ASSERT_LE(worst, 1e-13 * scale[i]) << "particle " << i << ", terms of " << scale[i];
      }
    }
    // Energies too: the drift study's measure.
    const BasicState<long double> sl = scalar_cast<long double>(p.initial);
    const Real e = p.system.energy(p.initial);
    EXPECT_NEAR(static_cast<Real>(extended.energy(sl)), e, 1e-13 * std::max(1.0, std::abs(e)));
  }
}

TEST(ScalarCast, TheStateConvertsExactlyToLongDoubleAndBack) {
  const Problem p = make_problem("figure-eight");
  const State back = scalar_cast<Real>(scalar_cast<long double>(p.initial));
  EXPECT_EQ(back, p.initial);
}

}  // namespace
}  // namespace odeval

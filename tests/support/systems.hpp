#pragma once
// Small systems built by hand for the tests.

#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/core/particle_system.hpp>

#include <memory>
#include <random>

namespace odeval::testing {

// Particle 0 pinned at the origin, particle 1 of mass m on a spring of
// stiffness k and rest length `rest` along x; displacement xi from rest.
struct Oscillator {
  ParticleSystem system;
  State state;
};

inline Oscillator oscillator(Real k, Real m, Real rest, Real xi, Real v, Real damping = 0) {
  VectorX mass(2);
  mass << 1, m;
  ParticleSystem sys(mass, {true, false});
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k, rest, damping}}, 2));
  State s(2);
  s.x().col(1) = Vec3(rest + xi, 0, 0);
  s.v().col(1) = Vec3(v, 0, 0);
  return {std::move(sys), std::move(s)};
}

inline Vec3 random_vec(std::mt19937_64& rng, Real scale = 1) {
  std::uniform_real_distribution<Real> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

// n free particles with random masses, positions and velocities.
inline State random_state(std::mt19937_64& rng, Index n) {
  State s(n);
  for (Index i = 0; i < n; ++i) {
    s.x().col(i) = random_vec(rng, 2);
    s.v().col(i) = random_vec(rng, 1);
  }
  return s;
}

inline VectorX random_masses(std::mt19937_64& rng, Index n) {
  std::uniform_real_distribution<Real> u(0.5, 2);
  VectorX m(n);
  for (Index i = 0; i < n; ++i) m[i] = u(rng);
  return m;
}

inline std::vector<Spring> random_springs(std::mt19937_64& rng, Index n, int count, Real damping) {
  std::uniform_int_distribution<Index> pick(0, n - 1);
  std::uniform_real_distribution<Real> u(0.5, 2);
  std::vector<Spring> springs;
  while (static_cast<int>(springs.size()) < count) {
    const Index i = pick(rng);
    const Index j = pick(rng);
    if (i != j) springs.push_back({i, j, 10 * u(rng), u(rng), damping * u(rng)});
  }
  return springs;
}

}  // namespace odeval::testing

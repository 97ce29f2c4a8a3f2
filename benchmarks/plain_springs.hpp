#pragma once
// A spring network under uniform gravity on plain arrays (xyz interleaved),
// copied edge by edge out of a core system's SpringNetwork (or a GridSprings'
// edges): the force a user would write by hand, with the same edges in the
// same order, the same per-spring data and the same arithmetic as
// SpringNetwork::accumulate, so that every baseline differs from the core
// only in how it is driven.

#include <odeval/core/particle_system.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace odeval::bench {

struct PlainSpring {
  std::size_t i;
  std::size_t j;
  double stiffness;
  double rest_length;
  double damping;
};

struct PlainSpringSystem {
  std::vector<PlainSpring> springs;
  std::vector<double> mass;
  std::vector<double> inverse_mass;  // 0 on pinned particles, as in the core
  std::array<double, 3> gravity{};

  [[nodiscard]] std::size_t particles() const { return mass.size(); }
};

// Throws std::invalid_argument unless the system's forces are exactly one
// SpringNetwork or GridSprings (copied as its edges()) followed by one
// UniformGravity (the built-in rope and cloth).
[[nodiscard]] PlainSpringSystem plain_copy(const ParticleSystem& system);

// f += the springs' forces. Damped: SpringNetwork's formula term for term;
// undamped: the elastic term only (a position-only force, what Odeint's
// symplectic steppers take), for networks whose damping is 0.
template <bool Damped>
void add_spring_forces(const PlainSpringSystem& s, const double* x, const double* v, double* f) {
  for (const PlainSpring& sp : s.springs) {
    const double* xi = x + 3 * sp.i;
    const double* xj = x + 3 * sp.j;
    const double d0 = xj[0] - xi[0];
    const double d1 = xj[1] - xi[1];
    const double d2 = xj[2] - xi[2];
    const double r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    const double u0 = d0 / r;
    const double u1 = d1 / r;
    const double u2 = d2 / r;
    double magnitude = sp.stiffness * (r - sp.rest_length);
    if constexpr (Damped) {
      const double* vi = v + 3 * sp.i;
      const double* vj = v + 3 * sp.j;
      const double rate = (vj[0] - vi[0]) * u0 + (vj[1] - vi[1]) * u1 + (vj[2] - vi[2]) * u2;
      magnitude += sp.damping * rate;
    }
    double* fi = f + 3 * sp.i;
    double* fj = f + 3 * sp.j;
    fi[0] += magnitude * u0;
    fi[1] += magnitude * u1;
    fi[2] += magnitude * u2;
    fj[0] -= magnitude * u0;
    fj[1] -= magnitude * u1;
    fj[2] -= magnitude * u2;
  }
}

// a = (springs + m g) / m, zero on pinned particles; overwrites a (3 N).
// The same order of summation as ParticleSystem::accelerations.
template <bool Damped>
void plain_accelerations(const PlainSpringSystem& s, const double* x, const double* v, double* a) {
  const std::size_t n = s.particles();
  std::fill(a, a + 3 * n, 0.0);
  add_spring_forces<Damped>(s, x, v, a);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t c = 0; c < 3; ++c) a[3 * p + c] = (a[3 * p + c] + s.mass[p] * s.gravity[c]) * s.inverse_mass[p];
  }
}

// The largest difference between the plain and the core accelerations at
// `state`, relative to the largest core acceleration: rounding level (or 0)
// when the copy is faithful.
[[nodiscard]] double plain_copy_discrepancy(const ParticleSystem& system, const PlainSpringSystem& plain,
                                            const State& state);

}  // namespace odeval::bench

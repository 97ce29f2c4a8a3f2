#include <odeval/core/forces/springs.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

// Masses 1 and 3 (reduced mass 3/4) on a spring with k = 3/4, so that the
// axial frequency is sqrt(k / mu) = 1; light damping (zeta = 1/30). Started
// stretched and spinning in 3-D while the pair drifts: the rotation couples
// to the stretch, so there is no closed form, but no external force acts and
// the spring force is central: momentum and angular momentum are conserved.
Problem spring_pair(const ProblemOptions& /*options*/) {
  constexpr Real m1 = 1;
  constexpr Real m2 = 3;
  constexpr Real k = 0.75;
  constexpr Real rest = 1;
  constexpr Real nu = 0.05;
  Problem p;
  p.system = ParticleSystem((VectorX(2) << m1, m2).finished(), {false, false});
  p.initial = State(2);
  p.initial.x().col(0) = Vec3(0, 0, 0);
  p.initial.x().col(1) = Vec3(1.2, 0.3, -0.1);
  p.initial.v().col(0) = Vec3(0.1, 0.5, 0.2);
  p.initial.v().col(1) = Vec3(0.3, -0.2, 0.4);
  p.system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k, rest, nu}}, 2));

  const Real mu = m1 * m2 / (m1 + m2);
  const Real w = std::sqrt(k / mu);
  const Real period = 2 * std::numbers::pi / w;
  p.scales.length = rest;
  p.scales.velocity = w * rest;
  p.scales.time = period;
  p.scales.energy = k * rest * rest;
  p.scales.momentum = (m1 + m2) * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * rest;
  p.run = periodic_run(period, 2, Real{0.1} / w);
  p.conserves_energy = false;
  p.conserves_momentum = true;
  p.conserves_angular_momentum = true;
  p.max_frequency = w;
  return p;
}

}  // namespace odeval::builtin

#include <odeval/core/forces/gravitation.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

Problem two_body(Real e) {
  constexpr Real m = 0.5;
  constexpr Real G = 1;
  const Real mu = G * (m + m);
  // Relative orbit started at pericentre: a = 1, specific energy -mu / (2 a).
  const Vec3 q0(1 - e, 0, 0);
  const Vec3 w0(0, std::sqrt((1 + e) / (1 - e)), 0);
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(2, m), {false, false});
  p.system.add(std::make_shared<Gravitation>(G));
  // Barycentric frame, equal masses: x1 = -q / 2, x2 = +q / 2.
  p.initial = State(2);
  p.initial.x().col(0) = -q0 / 2;
  p.initial.x().col(1) = q0 / 2;
  p.initial.v().col(0) = -w0 / 2;
  p.initial.v().col(1) = w0 / 2;

  const Real period = 2 * std::numbers::pi;  // 2 pi sqrt(a^3 / mu)
  const Real reduced_mass = m * m / (m + m);
  p.scales.length = 1;    // semi-major axis of the relative orbit
  p.scales.velocity = 1;  // sqrt(mu / a)
  p.scales.time = period;
  p.scales.energy = reduced_mass * mu / 2;  // |E0| = 1/8: the zero of gravitational potential is not arbitrary
  p.scales.momentum = (m + m) * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * p.scales.length;
  // The local time scale at pericentre is r / v = (1 - e)^{3/2} / sqrt(1 + e):
  // the eccentric orbit starts its ladder one halving finer.
  const int j = e > 0.3 ? 4 : 3;
  p.run = periodic_run(period, j, Real{0.1} * std::pow(1 - e, Real{1.5}) / std::sqrt(1 + e));
  // 12 levels: explicit Euler's error on an orbit stays above 5% of the
  // length scale down to dt_max / 2^7; four more halvings bring it into its
  // asymptotic range (the higher-order methods reach the roundoff floor there
  // and those points are left out of their fits).
  p.run.levels = 12;
  p.conserves_energy = true;
  p.conserves_momentum = true;
  p.conserves_angular_momentum = true;
  attach_closed_form(p, KeplerMapping{closed_form::KeplerOrbit{mu, q0, w0}, 0, 1, Vec3::Zero(), Vec3::Zero()});
  return p;
}

}  // namespace odeval::builtin

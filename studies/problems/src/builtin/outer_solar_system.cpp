#include <odeval/core/forces/gravitation.hpp>

#include "builtin.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace odeval::builtin {

namespace {

struct Body {
  Real mass;
  Real position[3];
  Real velocity[3];
};

// Hairer, Lubich, Wanner, Geometric Numerical Integration (2nd ed.), Sect.
// I.2.4, transcribed from studies/problems/data/outer-solar-system.json (a
// test checks every digit against that file). Masses relative to the Sun
// (with the inner planets' mass added), distances in AU, time in days;
// heliocentric at t = 0.
constexpr Real kG = 0.000295912208286;
constexpr std::array<Body, 6> kBodies = {{
    {1.00000597682, {0, 0, 0}, {0, 0, 0}},                                                               // Sun
    {0.000954786104043, {-3.5023653, -3.8169847, -1.5507963}, {0.00565429, -0.00412490, -0.00190589}},   // Jupiter
    {0.000285583733151, {9.0755314, -3.0458353, -1.6483708}, {0.00168318, 0.00483525, 0.00192462}},      // Saturn
    {0.0000437273164546, {8.3101420, -16.2901086, -7.2521278}, {0.00354178, 0.00137102, 0.00055029}},    // Uranus
    {0.0000517759138449, {11.4707666, -25.7294829, -10.8169456}, {0.00288930, 0.00114527, 0.00039677}},  // Neptune
    {1 / 1.3e8, {-15.5387357, -25.2225594, -3.1902382}, {0.00276725, -0.00170702, -0.00136504}},         // Pluto
}};
constexpr Index kJupiter = 1;

}  // namespace

Problem outer_solar_system(const ProblemOptions& /*options*/) {
  const Index n = kBodies.size();
  VectorX masses(n);
  Problem p;
  p.initial = State(n);
  for (Index i = 0; i < n; ++i) {
    const Body& b = kBodies[static_cast<std::size_t>(i)];
    masses[i] = b.mass;
    p.initial.x().col(i) = Vec3(b.position[0], b.position[1], b.position[2]);
    p.initial.v().col(i) = Vec3(b.velocity[0], b.velocity[1], b.velocity[2]);
  }
  p.system = ParticleSystem(masses, std::vector<bool>(static_cast<std::size_t>(n), false));
  p.system.add(std::make_shared<Gravitation>(kG));

  // Scales from Jupiter's heliocentric Kepler orbit: its semi-major axis by
  // vis-viva, a = 1 / (2 / r - v^2 / mu), its speed, and its period
  // T = 2 pi sqrt(a^3 / mu), mu = G (m_sun + m_jupiter): about 4333 days.
  const Real mu = kG * (masses[0] + masses[kJupiter]);
  const Real r = p.initial.x().col(kJupiter).norm();
  const Real v = p.initial.v().col(kJupiter).norm();
  const Real a = 1 / (2 / r - v * v / mu);
  const Real period = 2 * std::numbers::pi * std::sqrt(a * a * a / mu);
  p.scales.length = a;
  p.scales.velocity = v;
  p.scales.time = period;
  p.scales.energy = std::abs(p.system.energy(p.initial));
  p.scales.momentum = masses.sum() * v;
  p.scales.angular_momentum = p.scales.momentum * a;
  // dt_max = 0.137 T / 8 ~ 74 days (h w ~ 0.11 for Jupiter); drift with
  // h w = 0.1 for Jupiter over 300 of its periods.
  p.run = periodic_run(period, 3, Real{0.1} * period / (2 * std::numbers::pi));
  // 12 levels: explicit Euler's error on an orbit stays above 5% of the
  // length scale down to dt_max / 2^7; four more halvings bring it into its
  // asymptotic range (the higher-order methods reach the roundoff floor there
  // and those points are left out of their fits).
  p.run.levels = 12;
  p.conserves_energy = true;
  p.conserves_momentum = true;
  p.conserves_angular_momentum = true;
  return p;
}

}  // namespace odeval::builtin

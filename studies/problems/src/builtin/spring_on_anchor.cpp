#include <odeval/core/forces/springs.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

Problem spring_on_anchor(Real damping) {
  constexpr Real k = 1;
  constexpr Real m = 1;
  // Long against the amplitude (0.5): the motion stays linear (the mass never
  // reaches the anchor) even at the stability study's bound of 10 length
  // scales, so the measured limits are those of the linear oscillator.
  constexpr Real rest = 10;
  constexpr Real xi0 = 0.3;
  constexpr Real v0 = 0.4;
  const Real w0 = std::sqrt(k / m);
  // Particle 0: the anchor (pinned; its mass is irrelevant); particle 1: the mass.
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(2, m), {true, false});
  p.system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, k, rest, damping}}, 2));
  p.initial = State(2);
  p.initial.x().col(1) = Vec3(rest + xi0, 0, 0);
  p.initial.v().col(1) = Vec3(v0, 0, 0);

  const Real amplitude = std::hypot(xi0, v0 / w0);  // 0.5
  const Real period = 2 * std::numbers::pi / w0;    // natural period
  p.scales.length = amplitude;
  p.scales.velocity = w0 * amplitude;
  p.scales.time = period;
  p.scales.energy = k * amplitude * amplitude;
  p.scales.momentum = m * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * amplitude;
  // dt_max = 0.137 T / 4: h w0 = 0.215, finest h w0 = 0.0017.
  p.run = periodic_run(period, 2, Real{0.1} / w0);
  p.conserves_energy = damping == 0;
  // The anchor breaks momentum conservation; the spring force is central
  // about the anchor at the origin, so angular momentum is conserved.
  p.conserves_momentum = false;
  p.conserves_angular_momentum = true;
  p.max_frequency = w0;
  attach_closed_form(
      p, OscillatorMapping{closed_form::Oscillator1D{k, m, damping, xi0, v0}, 1, Vec3(rest, 0, 0), Vec3::UnitX()});
  return p;
}

}  // namespace odeval::builtin

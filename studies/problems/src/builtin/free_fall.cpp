#include <odeval/core/forces/uniform_gravity.hpp>

#include "builtin.hpp"

#include <cmath>

namespace odeval::builtin {

// A 1 kg body dropped from rest 10 m above the origin under standard gravity.
Problem free_fall(const ProblemOptions& /*options*/) {
  constexpr Real m = 1;
  constexpr Real height = 10;
  const Vec3 g = UniformGravity::standard();
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(1, m), {false});
  p.system.add(std::make_shared<UniformGravity>(g));
  p.initial = State(1);
  p.initial.x().col(0) = Vec3(0, height, 0);

  const Real fall_time = std::sqrt(2 * height / g.norm());
  p.scales.length = height;
  p.scales.velocity = std::sqrt(2 * g.norm() * height);  // speed at the ground
  p.scales.time = fall_time;
  p.scales.energy = m * g.norm() * height;
  p.scales.momentum = m * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * height;
  p.run = periodic_run(fall_time, 2, Real{0.05} * fall_time);
  // 20 fall times, not 300 "periods": the body falls as t^2, and after 300
  // fall times it would be 90000 heights below, past the 1000 scales at which
  // any run counts as blown up.
  p.run.drift_t_end = 20 * fall_time;
  p.conserves_energy = true;
  p.conserves_momentum = false;  // gravity is external
  // The body stays on the y axis, parallel to g: no torque about the origin.
  p.conserves_angular_momentum = true;
  attach_closed_form(p, ProjectileMapping{closed_form::Projectile{g, m, 0, p.initial.x().col(0), Vec3::Zero()}, 0});
  return p;
}

}  // namespace odeval::builtin

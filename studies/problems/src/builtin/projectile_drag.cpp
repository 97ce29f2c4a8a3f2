#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>

#include "builtin.hpp"

namespace odeval::builtin {

// A 1 kg body thrown from the origin at (10, 10, 0) m/s under standard
// gravity and linear drag c = 0.5 kg/s (drag time m / c = 2 s, terminal
// speed m g / c = 19.6 m/s).
Problem projectile_drag(const ProblemOptions& /*options*/) {
  constexpr Real m = 1;
  constexpr Real c = 0.5;
  const Vec3 g = UniformGravity::standard();
  const Vec3 v0(10, 10, 0);
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(1, m), {false});
  p.system.add(std::make_shared<UniformGravity>(g));
  p.system.add(std::make_shared<LinearDrag>(c));
  p.initial = State(1);
  p.initial.v().col(0) = v0;

  const Real drag_time = m / c;
  p.scales.velocity = v0.norm();
  p.scales.length = v0.squaredNorm() / g.norm();  // the drag-free range scale
  p.scales.time = drag_time;
  p.scales.energy = m * g.norm() * p.scales.length;  // = m V^2
  p.scales.momentum = m * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * p.scales.length;
  p.run = periodic_run(drag_time, 2, Real{0.05} * drag_time);
  attach_closed_form(p, ProjectileMapping{closed_form::Projectile{g, m, c, Vec3::Zero(), v0}, 0});
  return p;
}

}  // namespace odeval::builtin

#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/problems/frequency_bound.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

// 20 masses of 0.01 kg, 5 cm apart, on damped springs (k = 400 N/m: the top
// spring stretches about 10 % when the rope hangs), pinned at the first
// particle and released at rest from a straight horizontal line.
Problem rope(const ProblemOptions& /*options*/) {
  constexpr Index n = 20;
  constexpr Real m = 0.01;
  constexpr Real spacing = 0.05;
  constexpr Real k = 400;
  constexpr Real nu = 0.1;
  std::vector<bool> pinned(n, false);
  pinned[0] = true;
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(n, m), pinned);
  p.initial = State(n);
  for (Index i = 0; i < n; ++i) p.initial.x().col(i) = Vec3(spacing * static_cast<Real>(i), 0, 0);
  std::vector<Spring> springs;
  for (Index i = 0; i + 1 < n; ++i) {
    springs.push_back({i, i + 1, k, (p.initial.x().col(i + 1) - p.initial.x().col(i)).norm(), nu});
  }
  p.system.add(std::make_shared<SpringNetwork>(std::move(springs), n));
  p.system.add(std::make_shared<UniformGravity>());

  const Real g = -UniformGravity::standard().y();
  const Real length = spacing * static_cast<Real>(n - 1);
  const Real free_mass = m * static_cast<Real>(n - 1);
  const Real w_max = max_frequency_bound(p.system, p.initial);
  p.scales.length = length;
  p.scales.velocity = std::sqrt(g * length);
  p.scales.time = 2 * std::numbers::pi * std::sqrt(length / g);  // a pendulum of the rope's length
  p.scales.energy = free_mass * g * length;
  p.scales.momentum = free_mass * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * length;
  // A quarter swing, sampled 10 times; the ladder starts at h w_max <= 0.2,
  // where the springs' fastest mode is resolved.
  p.run.output_interval = p.scales.time / 40;
  p.run.t_end = 10 * p.run.output_interval;
  p.run.dt_max = std::ldexp(p.run.output_interval, -halvings_for(p.run.output_interval, w_max, 0.2));
  p.run.levels = 8;
  p.run.drift_t_end = 2 * p.scales.time;
  p.run.drift_dt = Real{0.3} / w_max;
  p.stiffness = Stiffness::stiff;
  p.max_frequency = w_max;
  return p;
}

}  // namespace odeval::builtin

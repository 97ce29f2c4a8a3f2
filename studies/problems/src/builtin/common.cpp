#include "builtin.hpp"

#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/problems/frequency_bound.hpp>

#include <cmath>
#include <numbers>

namespace odeval::builtin {

RunSettings periodic_run(Real period, int j, Real drift_dt) {
  RunSettings run;
  run.output_interval = Real{0.137} * period;
  run.t_end = 10 * run.output_interval;
  run.dt_max = std::ldexp(run.output_interval, -j);
  run.levels = 8;
  run.drift_t_end = 300 * period;
  run.drift_dt = drift_dt;
  return run;
}

int halvings_for(Real output_interval, Real frequency, Real h_w) {
  int j = 0;
  while (std::ldexp(output_interval, -j) * frequency > h_w) ++j;
  return j;
}

void set_swinging_network_scales(Problem& p, Real free_mass, Real length, int outputs, Real h_w, int levels) {
  const Real g = -UniformGravity::standard().y();
  const Real w_max = max_frequency_bound(p.system, p.initial);
  p.scales.length = length;
  p.scales.velocity = std::sqrt(g * length);
  p.scales.time = 2 * std::numbers::pi * std::sqrt(length / g);
  p.scales.energy = free_mass * g * length;
  p.scales.momentum = free_mass * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * length;
  p.run.output_interval = p.scales.time / 40;
  p.run.t_end = outputs * p.run.output_interval;
  p.run.dt_max = std::ldexp(p.run.output_interval, -halvings_for(p.run.output_interval, w_max, h_w));
  p.run.levels = levels;
  p.run.drift_t_end = 2 * p.scales.time;
  p.run.drift_dt = Real{0.3} / w_max;
  p.stiffness = Stiffness::stiff;
  p.max_frequency = w_max;
}

void attach_closed_form(Problem& problem, const ClosedForm& form) {
  problem.closed_form = form;
  problem.exact = make_exact_solution(form, problem.system, problem.initial, problem.t0);
}

}  // namespace odeval::builtin

#include "builtin.hpp"

#include <cmath>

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

void attach_closed_form(Problem& problem, const ClosedForm& form) {
  problem.closed_form = form;
  problem.exact = make_exact_solution(form, problem.system, problem.initial, problem.t0);
}

}  // namespace odeval::builtin

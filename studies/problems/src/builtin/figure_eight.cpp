#include <odeval/core/forces/gravitation.hpp>

#include "builtin.hpp"

#include <cmath>

namespace odeval::builtin {

// The Chenciner-Montgomery choreography, 14-digit values from Simo's
// computation (the 8 digits of the 2000 paper close the orbit only to ~1e-7).
Problem figure_eight(const ProblemOptions& /*options*/) {
  constexpr Real period = 6.32591398292621;
  const Vec3 x1(0.97000435669734, -0.24308753153583, 0);
  const Vec3 v3(-0.93240737144104, -0.86473146092102, 0);
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(3, 1), {false, false, false});
  p.system.add(std::make_shared<Gravitation>(1));
  p.initial = State(3);
  p.initial.x().col(0) = x1;
  p.initial.x().col(1) = -x1;
  p.initial.v().col(0) = -v3 / 2;
  p.initial.v().col(1) = -v3 / 2;
  p.initial.v().col(2) = v3;

  p.scales.length = 1;
  p.scales.velocity = 1;
  p.scales.time = period;
  p.scales.energy = std::abs(p.system.energy(p.initial));
  p.scales.momentum = 3 * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * p.scales.length;
  p.run = periodic_run(period, 3, Real{0.01} * period);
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

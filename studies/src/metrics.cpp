#include <odeval/studies/metrics.hpp>

#include <cmath>

namespace odeval {

Real position_error(const State& s, const State& ref, const Scales& scales) {
  return (s.x() - ref.x()).colwise().norm().maxCoeff() / scales.length;
}

Real velocity_error(const State& s, const State& ref, const Scales& scales) {
  return (s.v() - ref.v()).colwise().norm().maxCoeff() / scales.velocity;
}

Real momentum_drift(const Problem& p, const State& s) {
  return (p.system.momentum(s) - p.system.momentum(p.initial)).norm() / p.scales.momentum;
}

Real angular_momentum_drift(const Problem& p, const State& s) {
  return (p.system.angular_momentum(s) - p.system.angular_momentum(p.initial)).norm() / p.scales.angular_momentum;
}

Real excursion(const Problem& p, const State& s) {
  // The square root of the largest squared norm: the same value as the
  // largest norm, with one square root instead of one per particle.
  const Real dx = std::sqrt((s.x() - p.initial.x()).colwise().squaredNorm().maxCoeff()) / p.scales.length;
  const Real v = std::sqrt(s.v().colwise().squaredNorm().maxCoeff()) / p.scales.velocity;
  return std::max(dx, v);
}

}  // namespace odeval

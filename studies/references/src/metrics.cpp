#include <odeval/references/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace odeval::references {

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

Real coordinate_magnitude(const Problem& p) {
  const Real x = p.initial.x().size() ? p.initial.x().cwiseAbs().maxCoeff() / p.scales.length : 0;
  const Real v = p.initial.v().size() ? p.initial.v().cwiseAbs().maxCoeff() / p.scales.velocity : 0;
  return std::max({Real{1}, x, v});
}

}  // namespace odeval::references

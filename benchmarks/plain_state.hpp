#pragma once
// The 6 N first-order state on plain arrays (positions xyz interleaved, then
// velocities: the core State's layout) and its right-hand side on a plain
// spring system, as the library baselines (Odeint, GSL, CVODE) are given it.

#include "plain_springs.hpp"

#include <algorithm>
#include <vector>

namespace odeval::bench {

[[nodiscard]] inline std::vector<double> plain_state(const State& s) {
  return {s.data().data(), s.data().data() + s.data().size()};
}

// dy/dt = (v, a(x, v)) with the damped springs of `s`.
inline void plain_derivative(const PlainSpringSystem& s, const double* y, double* dydt) {
  const std::size_t n3 = 3 * s.particles();
  std::copy(y + n3, y + 2 * n3, dydt);
  plain_accelerations<true>(s, y, y + n3, dydt + n3);
}

}  // namespace odeval::bench

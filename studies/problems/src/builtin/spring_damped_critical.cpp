#include "builtin.hpp"

namespace odeval::builtin {

// Damping ratio zeta = 1: c = 2 zeta sqrt(k m) with k = m = 1.
Problem spring_damped_critical(const ProblemOptions& /*options*/) { return spring_on_anchor(2 * Real{1}); }

}  // namespace odeval::builtin

#include "builtin.hpp"

namespace odeval::builtin {

// Damping ratio zeta = 0.1: c = 2 zeta sqrt(k m) with k = m = 1.
Problem spring_damped_under(const ProblemOptions& /*options*/) { return spring_on_anchor(2 * Real{0.1}); }

}  // namespace odeval::builtin

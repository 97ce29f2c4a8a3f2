#include "builtin.hpp"

namespace odeval::builtin {

// Damping ratio zeta = 2: c = 2 zeta sqrt(k m) with k = m = 1.
Problem spring_damped_over(const ProblemOptions& /*options*/) { return spring_on_anchor(2 * Real{2}); }

}  // namespace odeval::builtin

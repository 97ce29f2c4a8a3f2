#include "builtin.hpp"

namespace odeval::builtin {

// Damping ratio 0.1, as spring-damped-under: the transient decays as
// e^{-0.1 t}, to 4e-3 of itself by the end of the first ten periods.
Problem spring_driven_damped(const ProblemOptions& /*options*/) { return driven_spring_on_anchor(2 * Real{0.1}); }

}  // namespace odeval::builtin

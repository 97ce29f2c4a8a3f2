#include "builtin.hpp"

namespace odeval::builtin {

// Eccentricity 0.6, as in Hairer-Lubich-Wanner.
Problem kepler_eccentric(const ProblemOptions& /*options*/) { return two_body(0.6); }

}  // namespace odeval::builtin

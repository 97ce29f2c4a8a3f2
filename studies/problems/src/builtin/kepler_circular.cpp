#include "builtin.hpp"

namespace odeval::builtin {

Problem kepler_circular(const ProblemOptions& /*options*/) { return two_body(0); }

}  // namespace odeval::builtin

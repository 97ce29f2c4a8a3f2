#include "builtin.hpp"

namespace odeval::builtin {

Problem spring_driven(const ProblemOptions& /*options*/) { return driven_spring_on_anchor(0); }

}  // namespace odeval::builtin

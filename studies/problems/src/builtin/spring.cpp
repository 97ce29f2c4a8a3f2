#include "builtin.hpp"

namespace odeval::builtin {

Problem spring(const ProblemOptions& /*options*/) { return spring_on_anchor(0); }

}  // namespace odeval::builtin

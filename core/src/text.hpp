#pragma once
// Number formatting for error messages (core-internal).

#include <odeval/core/real.hpp>

#include <sstream>
#include <string>

namespace odeval::detail {

inline std::string number(Real value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace odeval::detail

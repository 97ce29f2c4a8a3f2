#pragma once
// A number in a message, a note or a status cell: 6 significant digits
// ("0.0538", "1e-06"), as people read them. Tables hold the full values.

#include <odeval/core/real.hpp>

#include <sstream>
#include <string>

namespace odeval::detail {

inline std::string message_number(Real x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

}  // namespace odeval::detail

#pragma once
// Number formatting for error messages (core-internal).

#include <odeval/core/real.hpp>

#include <sstream>
#include <string>

namespace odeval::detail {

// Every scalar is shown as the double nearest it: enough for a message.
template <class S>
std::string number(S value) {
  std::ostringstream out;
  out.precision(17);
  out << static_cast<double>(value);
  return out.str();
}

}  // namespace odeval::detail

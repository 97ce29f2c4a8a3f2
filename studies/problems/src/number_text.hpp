#pragma once
// Shortest round-trip decimal text of a double (std::to_chars): reading it
// back with strtod gives the same bits. Used for CSV rows and messages.

#include <odeval/core/real.hpp>

#include <charconv>
#include <string>

namespace odeval::detail {

inline void append_number(std::string& out, Real value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

inline std::string number_text(Real value) {
  std::string out;
  append_number(out, value);
  return out;
}

// Built by appending: GCC 12 reports a false -Wrestrict on the equivalent
// chain of "(" + std::string + ... at -O3.
inline std::string vector_text(const Vec3& v) {
  std::string out = "(";
  append_number(out, v.x());
  out += ", ";
  append_number(out, v.y());
  out += ", ";
  append_number(out, v.z());
  out += ')';
  return out;
}

}  // namespace odeval::detail

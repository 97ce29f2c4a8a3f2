#pragma once
// Numbers as text, the one way odeval writes them: in full (the shortest
// decimal that reads back to the same double: table cells, scene files,
// error messages) or to a number of significant digits, as printf's %g does
// (notes and status sentences, read by people).

#include <charconv>
#include <string>
#include <system_error>

namespace odeval {

inline void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// Shortest round trip: strtod of the text gives the same bits.
[[nodiscard]] inline std::string number_text(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

// `significant` digits, %g's choice of fixed or exponent form ("0.0538",
// "1e-06").
[[nodiscard]] inline std::string number_text(double value, int significant) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, significant);
  return {buffer, result.ptr};
}

// "(x, y, z)", each in full. Built by appending: GCC 12 reports a false
// -Wrestrict on the equivalent chain of "(" + std::string + ... at -O3.
template <class Vector3>
[[nodiscard]] std::string vector_text(const Vector3& v) {
  std::string out = "(";
  append_number(out, v.x());
  out += ", ";
  append_number(out, v.y());
  out += ", ";
  append_number(out, v.z());
  out += ')';
  return out;
}

}  // namespace odeval

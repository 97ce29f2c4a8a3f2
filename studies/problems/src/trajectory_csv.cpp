#include <odeval/problems/trajectory_csv.hpp>

#include <odeval/core/number_text.hpp>

namespace odeval {

std::string trajectory_csv_header(Index particles) {
  static constexpr const char* kCoordinates[] = {"x", "y", "z", "vx", "vy", "vz"};
  std::string out = "t";
  for (Index i = 0; i < particles; ++i) {
    for (const char* c : kCoordinates) {
      out += ',';
      out += c;
      out += std::to_string(i);
    }
  }
  out += ",energy\n";
  return out;
}

void append_trajectory_csv_row(std::string& out, Real t, const State& state, Real energy) {
  append_number(out, t);
  const auto x = state.x();
  const auto v = state.v();
  for (Index i = 0; i < state.size(); ++i) {
    for (Index c = 0; c < 3; ++c) {
      out += ',';
      append_number(out, x(c, i));
    }
    for (Index c = 0; c < 3; ++c) {
      out += ',';
      append_number(out, v(c, i));
    }
  }
  out += ',';
  append_number(out, energy);
  out += '\n';
}

void write_trajectory_csv_row(std::ostream& out, Real t, const State& state, Real energy) {
  std::string row;
  append_trajectory_csv_row(row, t, state, energy);
  out << row;
}

}  // namespace odeval

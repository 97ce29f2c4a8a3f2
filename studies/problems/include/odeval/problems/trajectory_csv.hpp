#pragma once
// The trajectory CSV of `odeval run`: a header
//   t,x0,y0,z0,vx0,vy0,vz0,x1,...,vz{N-1},energy
// and one row per output time. Numbers are written in their shortest
// round-trip form, so a row holds the state exactly.

#include <odeval/core/state.hpp>

#include <ostream>
#include <string>

namespace odeval {

// The header line, ending in a newline.
[[nodiscard]] std::string trajectory_csv_header(Index particles);

// Appends one row (t, every particle's x y z vx vy vz, energy) and a newline.
void append_trajectory_csv_row(std::string& out, Real t, const State& state, Real energy);
void write_trajectory_csv_row(std::ostream& out, Real t, const State& state, Real energy);

}  // namespace odeval

#pragma once
// The built-in problems, by name. The table is immutable and built from one
// line per problem (src/catalog.cpp); each problem is made by its own
// factory in src/builtin/.

#include <odeval/problems/problem.hpp>

#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace odeval {

// Parameters of the built-in problems that a user may change.
struct ProblemOptions {
  int cloth_size = 16;         // cloth: n x n particles (n >= 2)
  bool cloth_bending = false;  // cloth: add bending springs (i, i+2) along both grid directions
};

using ProblemFactory = std::function<Problem(const ProblemOptions&)>;

struct ProblemEntry {
  std::string_view name;
  std::string_view description;  // one line, for `odeval list`
  ProblemFactory make;           // fills every field of Problem, name and description included
};

[[nodiscard]] std::span<const ProblemEntry> problem_catalog();

// Throws std::invalid_argument on an unknown name (listing the valid names,
// with a did-you-mean) or on invalid options.
[[nodiscard]] Problem make_problem(std::string_view name, const ProblemOptions& options = {});

[[nodiscard]] std::string problem_names(std::string_view separator = ", ");

}  // namespace odeval

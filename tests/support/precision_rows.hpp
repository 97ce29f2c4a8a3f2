#pragma once
// The rows of one precision of a study's table, for the precision tests:
// what must not depend on which other cases ran beside them.

#include <odeval/output/table.hpp>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

namespace odeval::testing {

// The rows whose `precision` is `precision` ("double", "float"), in order,
// their wall time (if the table has one) blanked: timing is not a result.
inline std::vector<std::vector<output::Cell>> rows_of(const output::Table& t, const std::string& precision) {
  const std::size_t p = output::column(t, "precision");
  const auto wall = std::find(t.columns.begin(), t.columns.end(), "wall_seconds");
  std::vector<std::vector<output::Cell>> out;
  for (auto row : t.rows) {
    if (std::get<std::string>(row[p]) != precision) continue;
    if (wall != t.columns.end()) row[static_cast<std::size_t>(wall - t.columns.begin())] = output::Cell{};
    out.push_back(row);
  }
  return out;
}

}  // namespace odeval::testing

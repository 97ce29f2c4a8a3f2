#pragma once
// A result table, rendered as CSV (machines), Markdown (people) and JSON
// (scripts, with a schema version and the run's manifest).

#include <odeval/core/real.hpp>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace odeval::output {

// Empty (monostate) cells are written as "" in CSV, "-" in Markdown and null
// in JSON, and so are non-finite numbers: a diverged run never shows as a
// number.
using Cell = std::variant<std::monostate, bool, std::int64_t, Real, std::string>;

struct Table {
  std::string name;   // file stem, e.g. "convergence"
  std::string title;  // heading for people
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  std::vector<std::string> notes;  // printed under the Markdown table
  bool markdown = true;            // false: CSV and JSON only (tables too wide to read)
  // For the tables of sharded studies: the index of the case each row belongs
  // to in the unsharded run (written as a last column "case" in CSV and
  // JSON), so that `odeval merge` can restore the unsharded order. Empty for
  // tables that every shard writes whole.
  std::vector<std::int64_t> case_index;
};

// Appends a row of case `case_index`.
void add_row(Table& t, std::int64_t case_index, std::vector<Cell> row);

[[nodiscard]] std::string to_csv(const Table& t);
[[nodiscard]] std::string to_markdown(const Table& t);

// Index of a column by name; throws std::out_of_range naming it.
[[nodiscard]] std::size_t column(const Table& t, const std::string& name);

}  // namespace odeval::output

#pragma once
// Combining the outputs of sharded runs (`--shard K/N`) into the tables an
// unsharded run writes.

#include <odeval/studies/table.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace odeval {

// A table read back from its JSON file; throws std::runtime_error naming
// `source` when the JSON is not an odeval table of this schema version.
[[nodiscard]] Table table_from_json(const nlohmann::json& j, const std::string& source);

struct MergedResults {
  std::vector<Table> tables;
  nlohmann::json manifest;  // the first shard's, without its timings
};

// Reads every table of the first folder from each folder. Tables with a
// "case" column are concatenated and put back in case order (rows of one
// case keep their order); tables without one (written whole by every shard)
// must agree and are taken once. Throws std::runtime_error naming the file
// on a missing or unreadable table, a case found in two shards, or shards
// that disagree.
[[nodiscard]] MergedResults merge_results(const std::vector<std::filesystem::path>& dirs);

}  // namespace odeval

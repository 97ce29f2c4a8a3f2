#pragma once
// Combining the outputs of sharded runs (`--shard K/N`) into the tables an
// unsharded run writes.

#include <odeval/output/table.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace odeval::output {

// A table read back from its JSON file; throws std::runtime_error naming
// `source` when the JSON is not an odeval table of this schema version.
[[nodiscard]] Table table_from_json(const nlohmann::json& j, const std::string& source);

struct MergedResults {
  std::vector<Table> tables;
  // manifests[i], of tables[i]: the first shard's, without its timings, with
  // the shards' reference counts added up and, in place of the shard's run
  // record, {"sweep": the shards' sweep, "merged_from": [{"folder", "run",
  // "shard"}]} for the merging run to complete.
  std::vector<nlohmann::json> manifests;
};

// Reads every table of the first folder from each folder. Tables with a
// "case" column are concatenated and put back in case order (rows of one
// case keep their order); tables without one (written whole by every shard)
// must agree and are taken once. A note all shards have in one place is
// kept; where their notes differ (a note on the shard's own cases), each
// shard's is kept, as "shard K/N: ...". Throws std::runtime_error naming the files
// and runs on a missing or unreadable table, a folder whose tables are not
// whole runs (run_record.hpp: torn_runs), copies of a table that are not the
// shards K/N, K = 0 .. N-1, of one sweep (another sweep, a shard missing or
// given twice, no run record), a case found in two shards, or shards that
// disagree.
[[nodiscard]] MergedResults merge_results(const std::vector<std::filesystem::path>& dirs);

}  // namespace odeval::output

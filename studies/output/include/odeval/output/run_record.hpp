#pragma once
// Which run wrote a table: every table's manifest carries a run record,
// {"id", "command", "started", "published", "sweep", "tables", "shard"?},
// so that a reader can tell the tables of one run from those of another
// (docs/outputs.md). Also the rule that says whether a folder's tables are
// whole runs.

#include <nlohmann/json.hpp>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace odeval::output {

struct RunIdentity {
  std::string id;       // 16 hex digits: a hash of the command line, revision, start time and process
  std::string command;  // the subcommand: convergence, study, merge, ...
  std::string started;  // UTC, ISO 8601 with microseconds
  // 16 hex digits: a hash of the subcommand, the options that decide the
  // computation and the build (revision, libraries, compiler). Shards of one
  // sweep and its unsharded run share it; --shard, --out, --jobs, --quiet,
  // --format, --no-report and the cache options are left out.
  std::string sweep;
};

// The options left out of a sweep: where a run writes, how fast, and what it
// prints, but not what it computes.
[[nodiscard]] bool is_run_control_option(const std::string& name);

// `settings`: option name -> the values given, of the options given.
[[nodiscard]] RunIdentity make_run_identity(const std::string& command, const std::string& command_line,
                                            const std::map<std::string, std::vector<std::string>>& settings,
                                            std::chrono::system_clock::time_point started);

// UTC, "2025-01-31T12:34:56.789012Z": sorts as the times do.
[[nodiscard]] std::string utc_timestamp(std::chrono::system_clock::time_point t);

// The record of a run that publishes `tables` now; "shard" only when given.
[[nodiscard]] nlohmann::json run_record(const RunIdentity& run, const std::vector<std::string>& tables,
                                        const std::string& shard = {});

// The run record of a table's JSON document, or null when it has none
// (written by an odeval without run records, or by hand).
[[nodiscard]] const nlohmann::json* run_record_of(const nlohmann::json& table_document);

// The JSON documents of a folder's tables, by table name. Returns what keeps
// them from being whole runs, one line per problem, or nothing: every run
// found must have each table it lists here, written by itself or by a run
// published later (which replaced it). A table missing, or held by a run
// published earlier (or without a run record), means a publication was cut
// short between its renames. `folder` names the files in the lines.
[[nodiscard]] std::vector<std::string> torn_runs(const std::string& folder,
                                                 const std::map<std::string, nlohmann::json>& tables);

}  // namespace odeval::output

#pragma once
// Writing study outputs: a table in its three formats, published with the
// rest of its run all or none (publication.hpp).

#include <odeval/output/publication.hpp>
#include <odeval/output/table.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace odeval::output {

inline constexpr int kSchemaVersion = 1;

// Writes `content` to `path` as a publication of one file: the previous file
// stays until the new one is complete and durable. Throws OutputError naming
// the path and the OS error.
void write_atomically(const std::filesystem::path& path, const std::string& content);

// {"schema_version", "table", "title", "columns", "rows": [{column: value}], "notes", "manifest"}
[[nodiscard]] nlohmann::json to_json(const Table& t, const nlohmann::json& manifest);

// Adds NAME.csv and NAME.md of every table, then every NAME.json (to_json,
// plus "files": the SHA-256 of its .csv and .md), manifests[i] for tables[i].
// The JSON files are renamed into place last, so that a table's JSON comes
// after its other files: a reader finds a .csv or .md of another run by its
// hash (docs/outputs.md).
void add_tables(Publication& publication, const std::vector<const Table*>& tables,
                const std::vector<nlohmann::json>& manifests);

// DIR/<name>.csv, .md and .json, as a publication of their own.
void write_table(const std::filesystem::path& dir, const Table& t, const nlohmann::json& manifest);

// Creates DIR (and parents) and checks that it can be written to; throws
// OutputError naming it and the OS error otherwise. Called before any work
// starts.
void prepare_output_dir(const std::filesystem::path& dir);

}  // namespace odeval::output

#pragma once
// Writing study outputs: atomically (a temporary file renamed into place, so
// an interrupted run leaves no half-written file), and in the three formats.

#include <odeval/studies/table.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace odeval {

inline constexpr int kSchemaVersion = 1;

// Writes `content` to `path` through a temporary file in the same folder.
// Throws std::runtime_error naming the path on failure.
void write_atomically(const std::filesystem::path& path, const std::string& content);

// {"schema_version", "table", "title", "columns", "rows": [{column: value}], "notes", "manifest"}
[[nodiscard]] nlohmann::json to_json(const Table& t, const nlohmann::json& manifest);

// DIR/<name>.csv, .md and .json.
void write_table(const std::filesystem::path& dir, const Table& t, const nlohmann::json& manifest);

// Creates DIR (and parents) and checks that it can be written to; throws
// std::runtime_error naming it otherwise. Called before any work starts.
void prepare_output_dir(const std::filesystem::path& dir);

}  // namespace odeval

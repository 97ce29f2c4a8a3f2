#include <odeval/output/build_info.hpp>
#include <odeval/output/run_record.hpp>
#include <odeval/output/sha256.hpp>

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <random>
#include <set>

namespace odeval::output {

namespace {

const nlohmann::json* string_field(const nlohmann::json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_string() ? &*it : nullptr;
}

std::string text_of(const nlohmann::json& record, const char* key) {
  const nlohmann::json* v = string_field(record, key);
  return v ? v->get<std::string>() : std::string();
}

}  // namespace

bool is_run_control_option(const std::string& name) {
  static const std::set<std::string> kRunControl = {"--shard",     "--out",      "--jobs",      "--quiet", "--format",
                                                    "--cache-dir", "--no-cache", "--no-report", "--help"};
  return kRunControl.count(name) != 0;
}

std::string utc_timestamp(std::chrono::system_clock::time_point t) {
  using namespace std::chrono;
  const auto since = t.time_since_epoch();
  const auto secs = floor<seconds>(since);
  const auto micros = duration_cast<microseconds>(since - secs).count();
  const std::time_t whole = secs.count();
  std::tm utc{};
  gmtime_r(&whole, &utc);
  char text[40];
  const std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + n, sizeof text - n, ".%06lldZ", static_cast<long long>(micros));
  return text;
}

RunIdentity make_run_identity(const std::string& command, const std::string& command_line,
                              const std::map<std::string, std::vector<std::string>>& settings,
                              std::chrono::system_clock::time_point started) {
  RunIdentity run;
  run.command = command;
  run.started = utc_timestamp(started);
  const std::string build = "revision " + git_revision() + "\nlibraries " + library_versions() + "\ncompiler " +
                            std::string(__VERSION__) + "\n";
  // Two runs started in the same microsecond (shards on one node) still
  // differ in their process and in the random part.
  std::random_device rd;
  run.id = sha256_hex(command_line + "\n" + build + run.started + "\npid " + std::to_string(::getpid()) + "\nrandom " +
                      std::to_string(rd()) + "\n")
               .substr(0, 16);
  std::string sweep = "odeval " + command + "\n";
  for (const auto& [name, values] : settings) {
    if (is_run_control_option(name)) continue;
    sweep += name;
    for (const auto& v : values) {  // as length:text, so that no value passes for two
      sweep += ' ';
      sweep += std::to_string(v.size());
      sweep += ':';
      sweep += v;
    }
    sweep += "\n";
  }
  run.sweep = sha256_hex(sweep + build).substr(0, 16);
  return run;
}

nlohmann::json run_record(const RunIdentity& run, const std::vector<std::string>& tables, const std::string& shard) {
  nlohmann::json record = {{"id", run.id},           {"command", run.command},
                           {"started", run.started}, {"published", utc_timestamp(std::chrono::system_clock::now())},
                           {"sweep", run.sweep},     {"tables", tables}};
  if (!shard.empty()) record["shard"] = shard;
  return record;
}

const nlohmann::json* run_record_of(const nlohmann::json& table_document) {
  const auto manifest = table_document.find("manifest");
  if (manifest == table_document.end() || !manifest->is_object()) return nullptr;
  const auto run = manifest->find("run");
  if (run == manifest->end() || !run->is_object() || !string_field(*run, "id")) return nullptr;
  return &*run;
}

std::vector<std::string> torn_runs(const std::string& folder, const std::map<std::string, nlohmann::json>& tables) {
  // Each run found, by id: its record (that of the first of its tables).
  std::map<std::string, const nlohmann::json*> runs;
  for (const auto& [name, document] : tables) {
    if (const nlohmann::json* run = run_record_of(document)) runs.emplace(text_of(*run, "id"), run);
  }
  std::vector<std::string> problems;
  for (const auto& [id, run] : runs) {
    const std::string published = text_of(*run, "published");
    const auto listed = run->find("tables");
    if (listed == run->end() || !listed->is_array()) continue;
    for (const auto& entry : *listed) {
      if (!entry.is_string()) continue;
      const std::string name = entry.get<std::string>();
      const std::string what = "run " + id + " (odeval " + text_of(*run, "command") + ", published " + published + ")";
      const auto held = tables.find(name);
      if (held == tables.end()) {
        problems.push_back(folder + "/" + name + ".json is missing: " + what + " wrote it");
        continue;
      }
      const nlohmann::json* holder = run_record_of(held->second);
      if (holder && text_of(*holder, "id") == id) continue;
      if (holder && text_of(*holder, "published") > published) continue;  // replaced by a later run
      problems.push_back(folder + "/" + name + ".json is from " +
                         (holder
                              ? "run " + text_of(*holder, "id") + " (published " + text_of(*holder, "published") + ")"
                              : std::string("a run without a run record")) +
                         ", earlier than " + what + ", which wrote it too");
    }
  }
  return problems;
}

}  // namespace odeval::output

#include <odeval/output/merge.hpp>
#include <odeval/output/output.hpp>
#include <odeval/output/run_record.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace odeval::output {

namespace fs = std::filesystem;

namespace {

Cell cell_from_json(const nlohmann::json& v) {
  if (v.is_null()) return {};
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_number_integer()) return v.get<std::int64_t>();
  if (v.is_number_float()) return v.get<Real>();
  if (v.is_string()) return v.get<std::string>();
  throw std::runtime_error("unexpected value " + v.dump());
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read it");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// The shards' reference work adds up (each solved or loaded its own).
void add_reference_counts(nlohmann::json& manifest, const nlohmann::json& table) {
  if (!table.contains("manifest")) return;
  const nlohmann::json& shard = table["manifest"];
  for (const char* count : {"reference_solves", "reference_cache_hits"}) {
    if (manifest.contains(count) && manifest[count].is_number_integer() && shard.contains(count) &&
        shard[count].is_number_integer()) {
      manifest[count] = manifest[count].get<std::int64_t>() + shard[count].get<std::int64_t>();
    }
  }
}

}  // namespace

Table table_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("schema_version") || j["schema_version"] != kSchemaVersion) {
    throw std::runtime_error(source + ": expected an odeval table with schema_version " +
                             std::to_string(kSchemaVersion));
  }
  Table t;
  try {
    t.name = j.at("table").get<std::string>();
    t.title = j.at("title").get<std::string>();
    t.notes = j.at("notes").get<std::vector<std::string>>();
    const auto columns = j.at("columns").get<std::vector<std::string>>();
    const bool cases = !columns.empty() && columns.back() == "case";
    t.columns.assign(columns.begin(), columns.end() - (cases ? 1 : 0));
    for (const auto& r : j.at("rows")) {
      std::vector<Cell> row;
      for (const auto& c : t.columns) row.push_back(cell_from_json(r.at(c)));
      t.rows.push_back(std::move(row));
      if (cases) t.case_index.push_back(r.at("case").get<std::int64_t>());
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
  return t;
}

namespace {

std::string text_of(const nlohmann::json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// Every JSON table of a folder, by name.
std::map<std::string, nlohmann::json> read_tables(const fs::path& dir) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".json" && e.is_regular_file())
      out.emplace(e.path().stem().string(), read_json(e.path()));
  }
  return out;
}

struct Shard {
  std::string file, run, sweep, command_line;
  unsigned index = 0, count = 1;  // an unsharded run is shard 0/1
};

Shard shard_of(const nlohmann::json& document, const std::string& file) {
  const nlohmann::json* run = run_record_of(document);
  Shard s;
  s.file = file;
  if (run) {
    s.run = text_of(*run, "id");
    s.sweep = text_of(*run, "sweep");
  }
  if (s.sweep.empty()) {
    throw std::runtime_error(file + ": no run record with a sweep (written by an older odeval?): cannot tell which " +
                             "sweep it is a shard of");
  }
  s.command_line = text_of(document.at("manifest"), "command_line");
  const std::string shard = text_of(*run, "shard");
  if (!shard.empty()) {
    char slash = 0;
    std::istringstream in(shard);
    if (!(in >> s.index >> slash >> s.count) || slash != '/' || s.count == 0 || s.index >= s.count) {
      throw std::runtime_error(file + ": its run record's shard '" + shard + "' is not K/N");
    }
  }
  return s;
}

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

// Checks that `shards` (one table's copies, one per folder) are the shards
// 0/N .. N-1/N of one sweep, each once; returns the manifest's run part.
nlohmann::json check_one_sweep(const std::string& name, const std::vector<Shard>& shards,
                               const std::vector<fs::path>& dirs) {
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    if (s.sweep != first.sweep) {
      throw std::runtime_error("merge: " + name + ": not shards of one sweep: " + first.file + " is of sweep " +
                               first.sweep + " (" + first.command_line + "), " + s.file + " of sweep " + s.sweep +
                               " (" + s.command_line + ")");
    }
    if (s.count != first.count) {
      throw std::runtime_error("merge: " + name + ": " + first.file + " is shard " + shard_text(first) + ", " + s.file +
                               " shard " + shard_text(s));
    }
  }
  std::vector<const Shard*> by_index(first.count, nullptr);
  for (const Shard& s : shards) {
    if (by_index[s.index]) {
      throw std::runtime_error("merge: " + name + ": " + by_index[s.index]->file + " and " + s.file +
                               " are both shard " + shard_text(s) + " (overlapping shards)");
    }
    by_index[s.index] = &s;
  }
  std::string missing;
  for (unsigned k = 0; k < first.count; ++k) {
    if (!by_index[k]) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.count);
  }
  if (!missing.empty()) {
    throw std::runtime_error("merge: " + name + ": shard " + missing + " of sweep " + first.sweep +
                             " is not among the folders given (" + std::to_string(shards.size()) + " of " +
                             std::to_string(first.count) + ")");
  }
  nlohmann::json from = nlohmann::json::array();
  for (std::size_t d = 0; d < shards.size(); ++d) {
    from.push_back({{"folder", dirs[d].string()}, {"run", shards[d].run}, {"shard", shard_text(shards[d])}});
  }
  return {{"sweep", first.sweep}, {"merged_from", from}};
}

// The notes of a merged table: a note every shard has in one place is kept;
// where the shards' notes differ (they describe the shard's own cases, e.g.
// how many runs miss their end time), each shard's note is kept, prefixed
// with "shard K/N: ".
std::vector<std::string> merged_notes(const std::vector<std::vector<std::string>>& notes,
                                      const std::vector<Shard>& shards) {
  std::size_t most = 0;
  for (const auto& n : notes) most = std::max(most, n.size());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < most; ++i) {
    bool same = true;
    for (const auto& n : notes) same = same && i < n.size() && n[i] == notes.front()[i];
    if (same) {
      out.push_back(notes.front()[i]);
      continue;
    }
    std::vector<std::size_t> order(notes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return shards[a].index < shards[b].index; });
    for (const std::size_t d : order) {
      if (i < notes[d].size()) out.push_back("shard " + shard_text(shards[d]) + ": " + notes[d][i]);
    }
  }
  return out;
}

}  // namespace

MergedResults merge_results(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw std::runtime_error("merge: no folders given");
  std::vector<std::map<std::string, nlohmann::json>> folders;
  for (const auto& d : dirs) {
    folders.push_back(read_tables(d));
    const std::vector<std::string> torn = torn_runs(d.string(), folders.back());
    if (!torn.empty()) {
      std::string why;
      for (const auto& t : torn) why += "; " + t;
      throw std::runtime_error("merge: " + d.string() + " does not hold whole runs (a publication cut short?)" + why);
    }
  }
  if (folders.front().empty()) throw std::runtime_error(dirs.front().string() + ": no tables (*.json) to merge");
  MergedResults out;
  for (const auto& [name, first_document] : folders.front()) {
    std::vector<const nlohmann::json*> copies;
    std::vector<Shard> shards;
    for (std::size_t d = 0; d < dirs.size(); ++d) {
      const fs::path file = dirs[d] / (name + ".json");
      const auto found = folders[d].find(name);
      if (found == folders[d].end()) throw std::runtime_error(file.string() + ": cannot read it (no such table)");
      copies.push_back(&found->second);
      shards.push_back(shard_of(found->second, file.string()));
    }
    nlohmann::json manifest = nlohmann::json::object();
    if (first_document.contains("manifest") && first_document["manifest"].is_object()) {
      manifest = first_document["manifest"];
    }
    manifest["run"] = check_one_sweep(name, shards, dirs);
    Table merged;
    std::vector<std::vector<std::string>> notes;
    std::map<std::int64_t, std::size_t> owner;  // case -> shard, to catch overlapping shards
    for (std::size_t d = 0; d < dirs.size(); ++d) {
      const fs::path file = dirs[d] / (name + ".json");
      const nlohmann::json& j = *copies[d];
      Table t = table_from_json(j, file.string());
      notes.push_back(t.notes);
      if (d == 0) {
        merged = std::move(t);
        for (auto c : merged.case_index) owner.emplace(c, 0);
        continue;
      }
      add_reference_counts(manifest, j);
      if (t.columns != merged.columns)
        throw std::runtime_error(file.string() + ": columns differ from the first shard's");
      if (t.case_index.empty()) {
        if (to_csv(t) != to_csv(merged)) throw std::runtime_error(file.string() + ": differs from the first shard's");
        continue;
      }
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        // A case has several rows, all in one shard.
        const auto [it, fresh] = owner.emplace(t.case_index[r], d);
        if (!fresh && it->second != d) {
          throw std::runtime_error(file.string() + ": case " + std::to_string(t.case_index[r]) + " is also in " +
                                   (dirs[it->second] / (name + ".json")).string() + " (overlapping shards)");
        }
        merged.rows.push_back(std::move(t.rows[r]));
        merged.case_index.push_back(t.case_index[r]);
      }
    }
    if (!merged.case_index.empty()) {
      std::vector<std::size_t> order(merged.rows.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return merged.case_index[a] < merged.case_index[b]; });
      Table sorted = merged;
      for (std::size_t k = 0; k < order.size(); ++k) {
        sorted.rows[k] = merged.rows[order[k]];
        sorted.case_index[k] = merged.case_index[order[k]];
      }
      merged = std::move(sorted);
    }
    merged.notes = merged_notes(notes, shards);
    manifest.erase("wall_seconds");
    manifest.erase("phase_seconds");
    out.tables.push_back(std::move(merged));
    out.manifests.push_back(std::move(manifest));
  }
  return out;
}

}  // namespace odeval::output

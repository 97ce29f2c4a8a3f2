#include <odeval/studies/merge.hpp>
#include <odeval/studies/output.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <stdexcept>

namespace odeval {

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

MergedResults merge_results(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw std::runtime_error("merge: no folders given");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dirs.front())) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::runtime_error(dirs.front().string() + ": no tables (*.json) to merge");
  MergedResults out;
  out.manifest = nlohmann::json::object();
  for (const auto& name : names) {
    Table merged;
    std::map<std::int64_t, std::size_t> owner;  // case -> shard, to catch overlapping shards
    for (std::size_t d = 0; d < dirs.size(); ++d) {
      const fs::path file = dirs[d] / (name + ".json");
      const nlohmann::json j = read_json(file);
      Table t = table_from_json(j, file.string());
      if (d == 0) {
        if (j.contains("manifest") && j["manifest"].is_object() && name == names.front()) out.manifest = j["manifest"];
        merged = std::move(t);
        for (auto c : merged.case_index) owner.emplace(c, 0);
        continue;
      }
      if (name == names.front()) add_reference_counts(out.manifest, j);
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
    out.tables.push_back(std::move(merged));
  }
  out.manifest.erase("wall_seconds");
  return out;
}

}  // namespace odeval

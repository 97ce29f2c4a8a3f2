#include <odeval/studies/output.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

namespace odeval {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& content) {
  // A unique temporary name beside the target: rename() is atomic only within
  // one file system, and concurrent writers must not share a temporary.
  std::random_device rd;
  std::string name = ".";
  name += path.filename().string();
  name += '.';
  name += std::to_string(rd());
  name += ".tmp";
  const fs::path tmp = path.parent_path() / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path.string() + ": cannot create " + tmp.string());
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + path.string() + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

nlohmann::json to_json(const Table& t, const nlohmann::json& manifest) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t n = 0; n < t.rows.size(); ++n) {
    const auto& row = t.rows[n];
    nlohmann::json r = nlohmann::json::object();
    for (std::size_t c = 0; c < row.size(); ++c) {
      r[t.columns[c]] = std::visit(
          [](const auto& v) -> nlohmann::json {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::monostate>) {
              return nullptr;
            } else if constexpr (std::is_same_v<T, Real>) {
              if (!std::isfinite(v)) return nullptr;
              return v;
            } else {
              return v;
            }
          },
          row[c]);
    }
    if (!t.case_index.empty()) r["case"] = t.case_index[n];
    rows.push_back(std::move(r));
  }
  std::vector<std::string> columns = t.columns;
  if (!t.case_index.empty()) columns.push_back("case");
  return {{"schema_version", kSchemaVersion},
          {"table", t.name},
          {"title", t.title},
          {"columns", columns},
          {"rows", rows},
          {"notes", t.notes},
          {"manifest", manifest}};
}

void write_table(const fs::path& dir, const Table& t, const nlohmann::json& manifest) {
  write_atomically(dir / (t.name + ".csv"), to_csv(t));
  write_atomically(dir / (t.name + ".md"), to_markdown(t));
  write_atomically(dir / (t.name + ".json"), to_json(t, manifest).dump(2) + "\n");
}

void prepare_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error("output folder " + dir.string() + ": cannot create it (" +
                             (ec ? ec.message() : std::string("not a directory")) + ")");
  }
  const fs::path probe = dir / ".odeval-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw std::runtime_error("output folder " + dir.string() + ": not writable");
  }
  fs::remove(probe, ec);
}

}  // namespace odeval

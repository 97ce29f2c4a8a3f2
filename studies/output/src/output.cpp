#include <odeval/output/output.hpp>

#include <odeval/output/sha256.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace odeval::output {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& content) {
  Publication publication(path.parent_path(), std::cerr);
  publication.add(path.filename().string(), content);
  publication.commit();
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

void add_tables(Publication& publication, const std::vector<const Table*>& tables,
                const std::vector<nlohmann::json>& manifests) {
  if (manifests.size() != tables.size()) throw std::logic_error("add_tables: one manifest per table");
  std::vector<nlohmann::json> files;
  for (const Table* t : tables) {
    std::string csv = to_csv(*t);
    files.push_back({{t->name + ".csv", sha256_hex(csv)}});
    publication.add(t->name + ".csv", std::move(csv));
    if (t->markdown) {
      std::string md = to_markdown(*t);
      files.back()[t->name + ".md"] = sha256_hex(md);
      publication.add(t->name + ".md", std::move(md));
    }
  }
  for (std::size_t i = 0; i < tables.size(); ++i) {
    nlohmann::json j = to_json(*tables[i], manifests[i]);
    j["files"] = std::move(files[i]);
    publication.add(tables[i]->name + ".json", j.dump(2) + "\n");
  }
}

void write_table(const fs::path& dir, const Table& t, const nlohmann::json& manifest) {
  Publication publication(dir, std::cerr);
  add_tables(publication, {&t}, {manifest});
  publication.commit();
}

void prepare_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw OutputError("output folder " + dir.string() + ": cannot create it (" +
                      (ec ? ec.message() : std::string("not a directory")) + ")");
  }
  const fs::path probe = dir / ".odeval-write-test";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw OutputError("output folder " + dir.string() + ": cannot write in it (" +
                      std::generic_category().message(errno) + ")");
  }
  ::close(fd);
  fs::remove(probe, ec);
}

}  // namespace odeval::output

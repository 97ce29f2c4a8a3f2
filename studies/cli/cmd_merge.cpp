// odeval merge DIR...: the outputs of sharded runs, combined into the tables
// of one unsharded run.
#include "common.hpp"

#include <odeval/output/merge.hpp>

#include <filesystem>
#include <iostream>

namespace odeval::cli {

using output::add_tables;
using output::merge_results;
using output::MergedResults;
using output::prepare_output_dir;
using output::Publication;
using output::run_record;
using output::Table;

namespace {

struct Args {
  std::vector<std::string> dirs;
  std::string out = "results";
};

int run(const Args& a, const Invocation& inv) {
  std::vector<std::filesystem::path> dirs;
  for (const auto& d : a.dirs) {
    if (!std::filesystem::is_directory(d)) throw UsageError("merge: no results folder " + d);
    dirs.emplace_back(d);
  }
  // Reads and checks everything before writing anything; folders that do
  // not hold the shards of one sweep are bad input.
  MergedResults merged;
  try {
    merged = merge_results(dirs);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  prepare_output_dir(a.out);
  std::vector<const Table*> tables;
  std::vector<std::string> names;
  for (const auto& t : merged.tables) {
    tables.push_back(&t);
    names.push_back(t.name);
  }
  // One run, the merge, publishes every table; each keeps its shards' sweep
  // and says which runs it was merged from.
  const nlohmann::json record = run_record(inv.run, names);
  for (auto& manifest : merged.manifests) {
    manifest["merged_by"] = inv.command_line;
    nlohmann::json run = record;
    run.update(manifest["run"]);
    manifest["run"] = std::move(run);
  }
  Publication publication(a.out, std::cerr);
  add_tables(publication, tables, merged.manifests);
  publication.commit();
  std::cerr << "odeval merge: " << merged.tables.size() << " tables from " << dirs.size() << " folders into " << a.out
            << "/\n";
  return 0;
}

}  // namespace

void add_merge(CLI::App& app, Invocation& inv) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("merge", "Combine the outputs of sharded runs (--shard K/N) into one set of tables");
  cmd->add_option("dirs", args->dirs, "Output folders of the shards")->required();
  cmd->add_option("--out,-o", args->out, "Output folder for the merged tables")->capture_default_str();
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv); }; });
}

}  // namespace odeval::cli

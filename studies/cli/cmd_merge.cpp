// odeval merge DIR...: the outputs of sharded runs, combined into the tables
// of one unsharded run.
#include "common.hpp"

#include <odeval/studies/merge.hpp>

#include <filesystem>
#include <iostream>

namespace odeval::cli {

namespace {

struct Args {
  std::vector<std::string> dirs;
  std::string out = "results";
};

int run(const Args& a, const std::string& command_line) {
  std::vector<std::filesystem::path> dirs;
  for (const auto& d : a.dirs) {
    if (!std::filesystem::is_directory(d)) throw UsageError("merge: no results folder " + d);
    dirs.emplace_back(d);
  }
  MergedResults merged = merge_results(dirs);  // reads everything before writing anything
  merged.manifest["merged_by"] = command_line;
  prepare_output_dir(a.out);
  for (const auto& t : merged.tables) write_table(a.out, t, merged.manifest);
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
  cmd->callback([&inv, args] { inv.action = [&inv, args] { return run(*args, inv.command_line); }; });
}

}  // namespace odeval::cli

// odeval merge's checks: the folders must hold whole runs, and each table's
// copies must be the shards 0/N .. N-1/N of one sweep, each once.
#include <odeval/output/merge.hpp>
#include <odeval/output/output.hpp>
#include <odeval/output/run_record.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace odeval {

using output::make_run_identity;
using output::merge_results;
using output::MergedResults;
using output::prepare_output_dir;
using output::run_record;
using output::RunIdentity;
using output::Table;
using output::write_atomically;
using output::write_table;
namespace {

namespace fs = std::filesystem;

class MergeFolders : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("odeval-merge-checks-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(root_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  // Shard K/N of a sweep of `problem`: the cases K, K + N, ... of a points
  // table (one row each, x = the case), and a summary every shard writes
  // whole. Returns the folder.
  fs::path write_shard(const std::string& folder, unsigned k, unsigned n, const std::string& problem = "spring",
                       const std::string& published = "2025-01-01T00:00:00.000000Z",
                       std::vector<std::string> notes = {}) {
    const RunIdentity run =
        make_run_identity("convergence", "odeval convergence -p " + problem,
                          {{"--problem", {problem}}, {"--shard", {std::to_string(k) + "/" + std::to_string(n)}}},
                          std::chrono::system_clock::now());
    nlohmann::json record = run_record(run, {"points", "summary"}, std::to_string(k) + "/" + std::to_string(n));
    record["published"] = published;
    const nlohmann::json manifest = {{"tool", "odeval"}, {"command_line", "odeval convergence"}, {"run", record}};
    const fs::path dir = root_ / folder;
    prepare_output_dir(dir);
    Table points;
    points.name = "points";
    points.title = "Points";
    points.columns = {"x"};
    points.notes = std::move(notes);
    for (unsigned c = k; c < 6; c += n) {
      points.rows.push_back({std::int64_t{c}});
      points.case_index.push_back(c);
    }
    write_table(dir, points, manifest);
    write_table(dir, summary(), manifest);
    return dir;
  }

  static Table summary() {
    Table t;
    t.name = "summary";
    t.title = "Summary";
    t.columns = {"what"};
    t.rows = {{std::string("the same in every shard")}};
    return t;
  }

  static std::string read_json_sweep(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in)["manifest"]["run"]["sweep"].get<std::string>();
  }

  // The message of merge_results' refusal, or "" when it merged.
  static std::string refusal(const std::vector<fs::path>& dirs) {
    try {
      (void)merge_results(dirs);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return {};
  }

  fs::path root_;
};

TEST_F(MergeFolders, ShardsOfOneSweepMergeInCaseOrderAndSayWhereTheyCameFrom) {
  const fs::path a = write_shard("s0", 0, 2), b = write_shard("s1", 1, 2);
  const MergedResults merged = merge_results({b, a});  // in any order
  ASSERT_EQ(merged.tables.size(), 2u);
  ASSERT_EQ(merged.manifests.size(), 2u);
  const Table& points = merged.tables[0];
  ASSERT_EQ(points.name, "points");
  ASSERT_EQ(points.rows.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) EXPECT_EQ(std::get<std::int64_t>(points.rows[c][0]), std::int64_t(c));
  const nlohmann::json& run = merged.manifests[0]["run"];
  EXPECT_EQ(run["sweep"], read_json_sweep(a / "points.json"));
  ASSERT_EQ(run["merged_from"].size(), 2u);
  EXPECT_EQ(run["merged_from"][0]["folder"], b.string());
  EXPECT_EQ(run["merged_from"][0]["shard"], "1/2");
  EXPECT_EQ(run["merged_from"][1]["shard"], "0/2");
  EXPECT_FALSE(run.contains("shard"));
}

// A note every shard has is the unsharded run's; one on a shard's own cases
// is kept for each shard, in shard order.
TEST_F(MergeFolders, NotesThatDifferBetweenShardsAreKeptPerShard) {
  const std::string t = "2025-01-01T00:00:00.000000Z";
  const fs::path a = write_shard("s0", 0, 2, "spring", t, {"errors / L", "3 runs miss their end", "last"});
  const fs::path b = write_shard("s1", 1, 2, "spring", t, {"errors / L", "2 runs miss their end", "last"});
  const MergedResults merged = merge_results({b, a});
  EXPECT_EQ(merged.tables[0].notes, (std::vector<std::string>{"errors / L", "shard 0/2: 3 runs miss their end",
                                                              "shard 1/2: 2 runs miss their end", "last"}));
}

TEST_F(MergeFolders, ShardsOfAnotherSweepAreRefusedNamingBothFiles) {
  const fs::path a = write_shard("s0", 0, 2), b = write_shard("s1", 1, 2, "kepler-eccentric");
  const std::string why = refusal({a, b});
  EXPECT_NE(why.find("not shards of one sweep"), std::string::npos) << why;
  EXPECT_NE(why.find((a / "points.json").string()), std::string::npos) << why;
  EXPECT_NE(why.find((b / "points.json").string()), std::string::npos) << why;
}

TEST_F(MergeFolders, AMissingShardIsRefused) {
  const std::string why = refusal({write_shard("s0", 0, 3), write_shard("s2", 2, 3)});
  EXPECT_NE(why.find("shard 1/3 of sweep"), std::string::npos) << why;
  EXPECT_NE(why.find("(2 of 3)"), std::string::npos) << why;
}

TEST_F(MergeFolders, TheSameShardTwiceIsRefused) {
  const std::string why = refusal({write_shard("s0", 0, 2), write_shard("again", 0, 2)});
  EXPECT_NE(why.find("are both shard 0/2 (overlapping shards)"), std::string::npos) << why;
}

TEST_F(MergeFolders, TablesWithoutARunRecordAreRefused) {
  const fs::path a = write_shard("s0", 0, 2), b = root_ / "unrecorded";
  prepare_output_dir(b);
  for (const char* name : {"points.json", "summary.json"}) {
    std::ifstream in(a / name);
    nlohmann::json j = nlohmann::json::parse(in);
    j["manifest"].erase("run");
    write_atomically(b / name, j.dump());
  }
  const std::string why = refusal({a, b});
  EXPECT_NE(why.find((b / "points.json").string() + ": no run record"), std::string::npos) << why;
}

// Shard 1's folder: its points from a run published after the summary's, and
// that later run wrote a summary too: it was cut short.
TEST_F(MergeFolders, AFolderHoldingAPublicationCutShortIsRefused) {
  const fs::path a = write_shard("s0", 0, 2);
  const fs::path b = write_shard("s1", 1, 2, "spring", "2025-01-01T00:00:00.000000Z");
  const fs::path later = write_shard("later", 1, 2, "spring", "2025-01-02T00:00:00.000000Z");
  fs::copy_file(later / "points.json", b / "points.json", fs::copy_options::overwrite_existing);
  const std::string why = refusal({a, b});
  EXPECT_NE(why.find(b.string() + " does not hold whole runs"), std::string::npos) << why;
  EXPECT_NE(why.find((b / "summary.json").string() + " is from run"), std::string::npos) << why;
}

}  // namespace
}  // namespace odeval

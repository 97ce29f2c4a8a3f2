// Run records: the run id and the sweep, and the rule that tells whole runs
// from a publication cut short between its renames.
#include <odeval/output/run_record.hpp>

#include <gtest/gtest.h>

#include <regex>

namespace odeval {

using output::make_run_identity;
using output::run_record;
using output::RunIdentity;
using output::torn_runs;
using output::utc_timestamp;
namespace {

using Settings = std::map<std::string, std::vector<std::string>>;

std::chrono::system_clock::time_point at_seconds(long long s, long long micros = 0) {
  return std::chrono::system_clock::time_point{std::chrono::seconds{s} + std::chrono::microseconds{micros}};
}

TEST(RunRecord, TimestampsAreUtcWithMicroseconds) {
  // 10^9 s after the epoch: 2001-09-09 01:46:40 UTC (11 574 days and 6 400 s).
  EXPECT_EQ(utc_timestamp(at_seconds(1'000'000'000, 1)), "2001-09-09T01:46:40.000001Z");
  EXPECT_EQ(utc_timestamp(at_seconds(0)), "1970-01-01T00:00:00.000000Z");
  EXPECT_LT(utc_timestamp(at_seconds(9, 999'999)), utc_timestamp(at_seconds(10)));  // as text, in time order
}

TEST(RunRecord, TheSweepIgnoresWhereAndHowFastButNotWhat) {
  const Settings base = {{"--problem", {"spring", "kepler-eccentric"}}, {"--integrator", {"rk4"}}};
  Settings sharded = base;
  sharded["--shard"] = {"1/4"};
  sharded["--out"] = {"sweep/shard-1"};
  sharded["--jobs"] = {"2"};
  sharded["--quiet"] = {"true"};
  sharded["--cache-dir"] = {"/tmp/cache"};
  sharded["--no-report"] = {"true"};
  const auto t = at_seconds(1'700'000'000);
  const RunIdentity a = make_run_identity("convergence", "odeval convergence ...", base, t);
  const RunIdentity b = make_run_identity("convergence", "odeval convergence ... --shard 1/4", sharded, t);
  EXPECT_EQ(a.sweep, b.sweep);
  EXPECT_TRUE(std::regex_match(a.id, std::regex("[0-9a-f]{16}"))) << a.id;
  EXPECT_TRUE(std::regex_match(a.sweep, std::regex("[0-9a-f]{16}"))) << a.sweep;
  EXPECT_NE(a.id, b.id);
  // The same command line at the same time, twice: two runs.
  EXPECT_NE(make_run_identity("convergence", "x", base, t).id, make_run_identity("convergence", "x", base, t).id);
  Settings other = base;
  other["--problem"] = {"kepler-eccentric", "spring"};  // another case order
  EXPECT_NE(make_run_identity("convergence", "x", other, t).sweep, a.sweep);
  EXPECT_NE(make_run_identity("drift", "x", base, t).sweep, a.sweep);
  // A value cannot pass for two: {"a b"} is not {"a", "b"}.
  EXPECT_NE(make_run_identity("drift", "x", {{"--dt", {"1 2"}}}, t).sweep,
            make_run_identity("drift", "x", {{"--dt", {"1", "2"}}}, t).sweep);
  EXPECT_EQ(a.started, "2023-11-14T22:13:20.000000Z");
}

TEST(RunRecord, RecordsTheTablesAndTheShard) {
  const RunIdentity run = make_run_identity("drift", "odeval drift", {}, at_seconds(0));
  const auto whole = run_record(run, {"drift", "drift_series"});
  EXPECT_EQ(whole["id"], run.id);
  EXPECT_EQ(whole["sweep"], run.sweep);
  EXPECT_EQ(whole["command"], "drift");
  EXPECT_EQ(whole["tables"], (nlohmann::json{"drift", "drift_series"}));
  EXPECT_FALSE(whole.contains("shard"));
  EXPECT_GT(whole["published"].get<std::string>(), run.started);
  EXPECT_EQ(run_record(run, {"drift"}, "0/2")["shard"], "0/2");
}

// A folder's table documents, each with a run record.
nlohmann::json table_of(const std::string& id, const std::string& published, std::vector<std::string> tables) {
  return {{"manifest", {{"run", {{"id", id}, {"command", "x"}, {"published", published}, {"tables", tables}}}}}};
}

TEST(RunRecord, WholeRunsAndLaterReplacementsAreNotTorn) {
  const std::string t1 = "2025-01-01T00:00:00.000000Z", t2 = "2025-01-02T00:00:00.000000Z";
  // One run.
  EXPECT_TRUE(torn_runs("r", {{"a", table_of("A", t1, {"a", "b"})}, {"b", table_of("A", t1, {"a", "b"})}}).empty());
  // A later run replaced a (all of its own tables are here): A's b stays.
  EXPECT_TRUE(torn_runs("r", {{"a", table_of("B", t2, {"a"})}, {"b", table_of("A", t1, {"a", "b"})}}).empty());
  // Tables without a run record list nothing.
  EXPECT_TRUE(torn_runs("r", {{"a", nlohmann::json::object()}}).empty());
}

TEST(RunRecord, APublicationCutShortIsTornNamingTheTablesAndRuns) {
  const std::string t1 = "2025-01-01T00:00:00.000000Z", t2 = "2025-01-02T00:00:00.000000Z";
  // B renamed a into place and was stopped before b: b is still A's, older.
  const auto torn = torn_runs("r", {{"a", table_of("B", t2, {"a", "b"})}, {"b", table_of("A", t1, {"a", "b"})}});
  ASSERT_EQ(torn.size(), 1u);
  EXPECT_NE(torn[0].find("r/b.json is from run A"), std::string::npos) << torn[0];
  EXPECT_NE(torn[0].find("earlier than run B"), std::string::npos) << torn[0];
  // ... into a folder without b.
  const auto missing = torn_runs("r", {{"a", table_of("B", t2, {"a", "b"})}});
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("r/b.json is missing: run B"), std::string::npos) << missing[0];
  // ... over a table without a run record.
  const auto unrecorded = torn_runs("r", {{"a", table_of("B", t2, {"a", "b"})}, {"b", nlohmann::json::object()}});
  ASSERT_EQ(unrecorded.size(), 1u);
  EXPECT_NE(unrecorded[0].find("r/b.json is from a run without a run record"), std::string::npos) << unrecorded[0];
}

}  // namespace
}  // namespace odeval

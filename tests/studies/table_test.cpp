// Tables in their three formats, and atomic writes.
#include <odeval/output/output.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace odeval {

using output::Cell;
using output::kSchemaVersion;
using output::prepare_output_dir;
using output::Table;
using output::to_csv;
using output::to_json;
using output::to_markdown;
using output::write_table;
namespace {

Table sample() {
  Table t;
  t.name = "sample";
  t.title = "Sample";
  t.columns = {"name", "value", "count", "flag"};
  t.rows.push_back({std::string("a,b \"q\""), 0.1, std::int64_t{3}, true});
  t.rows.push_back({std::string("nan"), std::nan(""), Cell{}, false});
  return t;
}

TEST(Table, CsvKeepsEveryBitAndQuotes) {
  EXPECT_EQ(to_csv(sample()), "name,value,count,flag\n\"a,b \"\"q\"\"\",0.10000000000000001,3,true\nnan,,,false\n");
}

TEST(Table, MarkdownShowsNonFiniteAsADash) {
  const std::string md = to_markdown(sample());
  EXPECT_NE(md.find("| nan | - | - | false |"), std::string::npos) << md;
}

TEST(Table, JsonHasTheSchemaVersionAndNullForNonFinite) {
  const auto j = to_json(sample(), {{"tool", "odeval"}});
  EXPECT_EQ(j["schema_version"], kSchemaVersion);
  EXPECT_TRUE(j["rows"][1]["value"].is_null());
  EXPECT_EQ(j["rows"][0]["count"], 3);
  EXPECT_EQ(j["manifest"]["tool"], "odeval");
}

TEST(Output, WritesAtomicallyAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "odeval-output-test";
  std::filesystem::remove_all(dir);
  prepare_output_dir(dir);
  write_table(dir, sample(), {});
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"sample.csv", "sample.json", "sample.md"}));
  std::filesystem::remove_all(dir);
}

TEST(Output, RefusesAnUnwritableFolderNamingIt) {
  try {
    prepare_output_dir("/proc/odeval-cannot-be-here");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/odeval-cannot-be-here"), std::string::npos);
  }
}

}  // namespace
}  // namespace odeval

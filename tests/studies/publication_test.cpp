// Publications, all or none: every file-system call a publication makes is
// made to fail in turn (the k-th of them, for every k), and the folder must
// then hold exactly what it held before, or, once the renames are durable,
// the new files; the messages name the file and the OS error.
#include <odeval/output/output.hpp>
#include <odeval/output/publication.hpp>
#include <odeval/output/sha256.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace odeval {

using output::add_tables;
using output::FileSystemCalls;
using output::OutputError;
using output::posix_file_system;
using output::Publication;
using output::sha256_hex;
using output::Table;
namespace {

namespace fs = std::filesystem;

using Files = std::map<std::string, std::string>;  // name -> bytes

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("odeval-publication-test-" + std::to_string(::getpid()) + "-" +
                                         info->test_suite_name() + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file of the folder (hidden ones too) with its bytes; a folder as "<folder>".
Files snapshot(const fs::path& dir) {
  Files out;
  for (const auto& e : fs::directory_iterator(dir)) {
    out[e.path().filename().string()] = e.is_directory() ? "<folder>" : read_file(e.path());
  }
  return out;
}

void lay_out(const fs::path& dir, const Files& files) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, bytes] : files) std::ofstream(dir / name, std::ios::binary) << bytes;
}

// The previous run's files, one file that is no part of any publication, and
// the new run's files: a.csv and a.json replace earlier ones, b.md is new.
const Files kBefore = {{"a.csv", "old a csv\n"}, {"a.json", "{\"old\": 1}\n"}, {"notes.txt", "not ours\n"}};
const std::vector<std::pair<std::string, std::string>> kNew = {
    {"a.csv", "new a csv, longer than the old one\n"}, {"b.md", "| new b |\n"}, {"a.json", "{\"new\": 2}\n"}};

Files after_success() {
  Files out = kBefore;
  for (const auto& [name, bytes] : kNew) out[name] = bytes;
  return out;
}

// The operating system's calls, recorded; the k-th of them (from 1) fails
// with `err` instead of being made, or with `persistent` every call from the
// k-th on (a disk turning read-only). A failed close still releases the
// descriptor, as on Linux. Without hard links, link() fails with EPERM as on
// FAT: that is the file system, not a fault.
class FaultyCalls final : public FileSystemCalls {
 public:
  struct Call {
    std::string kind;
    fs::path path;  // for write, sync and close: the file the descriptor was opened on
  };
  FaultyCalls(std::size_t fail_at = 0, int err = 0, bool persistent = false)
      : fail_at_(fail_at), err_(err), persistent_(persistent) {}
  std::vector<Call> calls;
  bool hard_links = true;
  std::size_t max_write = static_cast<std::size_t>(-1);

  int create(const fs::path& path, int& fd) override {
    if (const int e = fault("create", path)) return e;
    const int result = real_.create(path, fd);
    if (result == 0) opened_[fd] = path;
    return result;
  }
  int write(int fd, std::string_view data, std::size_t& written) override {
    if (const int e = fault("write", opened_.at(fd))) return e;
    return real_.write(fd, data.substr(0, std::min(max_write, data.size())), written);
  }
  int sync(int fd) override {
    if (const int e = fault("sync", opened_.at(fd))) return e;
    return real_.sync(fd);
  }
  int close(int fd) override {
    const int e = fault("close", opened_.at(fd));
    const int result = real_.close(fd);
    opened_.erase(fd);
    return e ? e : result;
  }
  int link(const fs::path& existing, const fs::path& new_name) override {
    if (const int e = fault("link", existing)) return e;
    if (!hard_links) return EPERM;
    return real_.link(existing, new_name);
  }
  int rename(const fs::path& from, const fs::path& to) override {
    if (const int e = fault("rename", to)) return e;
    return real_.rename(from, to);
  }
  int remove(const fs::path& path) override {
    if (const int e = fault("remove", path)) return e;
    return real_.remove(path);
  }
  int sync_folder(const fs::path& dir) override {
    if (const int e = fault("sync_folder", dir)) return e;
    return real_.sync_folder(dir);
  }
  int check_target(const fs::path& path) override {
    if (const int e = fault("check", path)) return e;
    return real_.check_target(path);
  }

 private:
  int fault(const char* kind, const fs::path& path) {
    calls.push_back({kind, path});
    const std::size_t n = calls.size();
    return fail_at_ != 0 && (n == fail_at_ || (persistent_ && n > fail_at_)) ? err_ : 0;
  }
  FileSystemCalls& real_ = posix_file_system();
  std::size_t fail_at_;
  int err_;
  bool persistent_;
  std::map<int, fs::path> opened_;
};

// Publishes kNew into `dir` through `calls`; returns the error message, or
// empty on success.
std::string publish_new(const fs::path& dir, FileSystemCalls& calls, std::ostream& warnings) {
  Publication p(dir, warnings, calls);
  for (const auto& [name, bytes] : kNew) p.add(name, bytes);
  try {
    p.commit();
  } catch (const OutputError& e) {
    return e.what();
  }
  return {};
}

std::vector<std::string> kinds(const std::vector<FaultyCalls::Call>& calls) {
  std::vector<std::string> out;
  for (const auto& c : calls) out.push_back(c.kind);
  return out;
}

// The file a failed call was about, as the message must name it: the
// publication's file whose name the call's path holds, or the folder.
fs::path subject(const fs::path& dir, const FaultyCalls::Call& call) {
  const std::string file = call.path.filename().string();
  for (const auto& [name, bytes] : kNew) {
    if (file == name || file.rfind("." + name + ".", 0) == 0) return dir / name;
  }
  return dir;
}

std::size_t last_index_of(const std::vector<std::string>& kinds, const std::string& kind) {
  for (std::size_t i = kinds.size(); i-- > 0;) {
    if (kinds[i] == kind) return i;
  }
  return kinds.size();
}

// The protocol, written out: check the targets, write and sync every
// temporary, give every previous file a second name, sync the folder, rename
// every file into place, sync the folder (the commit point), and remove the
// previous files' second names.
TEST(Publication, StagesSyncsRenamesSyncsThenDropsThePreviousFiles) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  FaultyCalls calls;
  std::ostringstream warnings;
  ASSERT_EQ(publish_new(dir.path(), calls, warnings), "");
  const std::vector<std::string> staged = {"create", "write", "sync", "close"};
  std::vector<std::string> expected = {"check", "check", "check"};
  for (int i = 0; i < 3; ++i) expected.insert(expected.end(), staged.begin(), staged.end());
  for (const char* k :
       {"link", "link", "link", "sync_folder", "rename", "rename", "rename", "sync_folder", "remove", "remove"}) {
    expected.emplace_back(k);
  }
  EXPECT_EQ(kinds(calls.calls), expected);
  // Renamed in the order added.
  std::vector<std::string> renamed;
  for (const auto& c : calls.calls) {
    if (c.kind == "rename") renamed.push_back(c.path.filename().string());
  }
  EXPECT_EQ(renamed, (std::vector<std::string>{"a.csv", "b.md", "a.json"}));
  EXPECT_EQ(snapshot(dir.path()), after_success());
  EXPECT_EQ(warnings.str(), "");
}

// For every k: the k-th call fails with ENOSPC, then with EIO.
void expect_all_or_none_for_every_k(bool hard_links) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  FaultyCalls counting;
  counting.hard_links = hard_links;
  std::ostringstream quiet;
  ASSERT_EQ(publish_new(dir.path(), counting, quiet), "");
  const std::vector<std::string> sequence = kinds(counting.calls);
  const std::size_t commit = last_index_of(sequence, "sync_folder");  // 0-based
  ASSERT_LT(commit, sequence.size());
  for (const int err : {ENOSPC, EIO}) {
    for (std::size_t k = 1; k <= sequence.size(); ++k) {
      SCOPED_TRACE("call " + std::to_string(k) + " (" + sequence[k - 1] + ") fails with " + std::strerror(err));
      lay_out(dir.path(), kBefore);
      FaultyCalls calls(k, err);
      calls.hard_links = hard_links;
      std::ostringstream warnings;
      const std::string message = publish_new(dir.path(), calls, warnings);
      ASSERT_EQ(kinds(calls.calls).at(k - 1), sequence[k - 1]);
      if (k - 1 <= commit) {
        // Before the commit point: nothing published, nothing left over.
        EXPECT_NE(message, "");
        EXPECT_NE(message.find("cannot write " + subject(dir.path(), calls.calls[k - 1]).string() + ": " +
                               std::strerror(err)),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("nothing was published"), std::string::npos) << message;
        EXPECT_EQ(snapshot(dir.path()), kBefore);
      } else {
        // Removing a previous file's second name: the new files are published,
        // and the leftover (the previous bytes) is named in a warning.
        EXPECT_EQ(message, "");
        Files seen = snapshot(dir.path());
        const std::string left = calls.calls[k - 1].path.filename().string();
        ASSERT_EQ(seen.count(left), 1u) << left;
        const std::string target = subject(dir.path(), calls.calls[k - 1]).filename().string();
        EXPECT_EQ(seen[left], kBefore.at(target));
        seen.erase(left);
        EXPECT_EQ(seen, after_success());
        EXPECT_NE(warnings.str().find(calls.calls[k - 1].path.string()), std::string::npos) << warnings.str();
        EXPECT_NE(warnings.str().find(std::strerror(err)), std::string::npos) << warnings.str();
      }
    }
  }
}

TEST(Publication, AnyOneFailingCallLeavesThePreviousFilesByteForByte) { expect_all_or_none_for_every_k(true); }

// Without hard links the previous file is renamed aside just before its
// replacement, and renamed back on failure.
TEST(Publication, WithoutHardLinksAnyOneFailingCallLeavesThePreviousFiles) { expect_all_or_none_for_every_k(false); }

TEST(Publication, WithoutHardLinksThePreviousFileIsMovedAsideThenReplaced) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  FaultyCalls calls;
  calls.hard_links = false;
  std::ostringstream warnings;
  ASSERT_EQ(publish_new(dir.path(), calls, warnings), "");
  std::vector<std::string> renamed;
  for (const auto& c : calls.calls) {
    if (c.kind == "rename") renamed.push_back(c.path.filename().string());
  }
  // a.csv aside then in place, b.md likewise (no previous one: ENOENT), a.json.
  ASSERT_EQ(renamed.size(), 6u);
  EXPECT_EQ(renamed[1], "a.csv");
  EXPECT_EQ(renamed[3], "b.md");
  EXPECT_EQ(renamed[5], "a.json");
  EXPECT_EQ(snapshot(dir.path()), after_success());
}

// A disk that turns read-only at the k-th call: nothing can be restored or
// removed from then on. Every file still holds one whole version, the
// previous or the new, never part of one; a previous file is never lost; and
// the message names every file that changed and every file left over.
TEST(Publication, AFailureThatPersistsLeavesWholeFilesAndSaysWhichAreNew) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  FaultyCalls counting;
  std::ostringstream quiet;
  ASSERT_EQ(publish_new(dir.path(), counting, quiet), "");
  const std::vector<std::string> sequence = kinds(counting.calls);
  const std::size_t commit = last_index_of(sequence, "sync_folder");
  int mixed_outcomes = 0;
  for (std::size_t k = 1; k <= sequence.size(); ++k) {
    SCOPED_TRACE("calls from " + std::to_string(k) + " (" + sequence[k - 1] + ") on fail");
    lay_out(dir.path(), kBefore);
    FaultyCalls calls(k, EROFS, true);
    std::ostringstream warnings;
    const std::string message = publish_new(dir.path(), calls, warnings);
    EXPECT_EQ(message.empty(), k - 1 > commit) << message;
    const Files seen = snapshot(dir.path());
    const Files after = after_success();
    for (const auto& [name, bytes] : seen) {
      if (name[0] == '.') {  // a temporary or a previous version left over: named
        const bool named = message.find(name) != std::string::npos || warnings.str().find(name) != std::string::npos;
        EXPECT_TRUE(named) << name << ": " << message << warnings.str();
      } else if (kBefore.count(name) && bytes == kBefore.at(name)) {
        continue;
      } else {
        EXPECT_EQ(bytes, after.at(name)) << name;
        if (!message.empty()) {
          EXPECT_NE(message.find((dir.path() / name).string() + " holds this run's version"), std::string::npos)
              << message;
          ++mixed_outcomes;
        }
      }
    }
    for (const auto& [name, bytes] : kBefore) {
      EXPECT_EQ(seen.count(name), 1u) << name << " is gone";
      bool kept = false;  // the previous bytes, under its name or left over beside it
      for (const auto& [other, other_bytes] : seen) kept = kept || other_bytes == bytes;
      EXPECT_TRUE(kept || k - 1 > commit) << "the previous " << name << " is lost";
    }
  }
  EXPECT_GT(mixed_outcomes, 0);  // the case the message must describe did occur
}

TEST(Publication, ShortWritesAreCarriedOn) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  FaultyCalls calls;
  calls.max_write = 3;
  std::ostringstream warnings;
  ASSERT_EQ(publish_new(dir.path(), calls, warnings), "");
  EXPECT_EQ(snapshot(dir.path()), after_success());
  std::size_t writes = 0, expected = 0;
  for (const auto& c : calls.calls) writes += c.kind == "write";
  for (const auto& [name, bytes] : kNew) expected += (bytes.size() + 2) / 3;
  EXPECT_EQ(writes, expected);
}

TEST(Publication, ADirectoryInTheWayIsRefusedBeforeAnythingIsWritten) {
  const TempDir dir;
  lay_out(dir.path(), kBefore);
  fs::create_directory(dir.path() / "b.md");
  const Files before = snapshot(dir.path());
  std::ostringstream warnings;
  const std::string message = publish_new(dir.path(), posix_file_system(), warnings);
  EXPECT_NE(message.find("cannot write " + (dir.path() / "b.md").string() + ": " + std::strerror(EISDIR)),
            std::string::npos)
      << message;
  EXPECT_EQ(snapshot(dir.path()), before);
  EXPECT_TRUE(fs::is_directory(dir.path() / "b.md"));
}

TEST(Publication, RefusesNamesThatAreNotFileNames) {
  const TempDir dir;
  std::ostringstream warnings;
  Publication p(dir.path(), warnings);
  EXPECT_THROW(p.add("sub/a.csv", "x"), std::invalid_argument);
  EXPECT_THROW(p.add("", "x"), std::invalid_argument);
  EXPECT_THROW(p.add("..", "x"), std::invalid_argument);
  p.add("a.csv", "x");
  EXPECT_THROW(p.add("a.csv", "y"), std::invalid_argument);
}

// A run's tables: every .csv and .md first, then every .json, each JSON
// recording the SHA-256 of the .csv and .md beside it as written.
TEST(Publication, TablesPublishTheirJsonLastWithTheHashesOfTheirOtherFiles) {
  const TempDir dir;
  Table first, second;
  first.name = "first";
  first.title = "First";
  first.columns = {"x"};
  first.rows = {{Real{0.5}}};
  second = first;
  second.name = "second";
  FaultyCalls calls;
  std::ostringstream warnings;
  Publication p(dir.path(), warnings, calls);
  const nlohmann::json manifest = {{"tool", "odeval"}};
  add_tables(p, {&first, &second}, {manifest, manifest});
  p.commit();
  std::vector<std::string> renamed;
  for (const auto& c : calls.calls) {
    if (c.kind == "rename") renamed.push_back(c.path.filename().string());
  }
  EXPECT_EQ(renamed, (std::vector<std::string>{"first.csv", "first.md", "second.csv", "second.md", "first.json",
                                               "second.json"}));
  for (const char* name : {"first", "second"}) {
    const auto j = nlohmann::json::parse(read_file(dir.path() / (std::string(name) + ".json")));
    for (const char* ext : {".csv", ".md"}) {
      const std::string file = std::string(name) + ext;
      EXPECT_EQ(j["files"][file], sha256_hex(read_file(dir.path() / file))) << file;
    }
  }
}

}  // namespace
}  // namespace odeval

#pragma once
// Publishing a run's files all or none: every file is written to a temporary
// beside its target and made durable, and only then are they renamed into
// place; any failure before the last rename is durable restores the previous
// files and removes every temporary. docs/outputs.md states the guarantee and
// the window that remains (a process killed between two renames).

#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::output {

// The outputs could not be written: a folder that cannot be created or
// written, or a publication that failed (the message names the file and the
// OS error, and says what the folder holds).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file-system calls a publication makes, each one call so that a test
// can make any one of them fail. Each returns 0 or an errno value.
class FileSystemCalls {
 public:
  virtual ~FileSystemCalls() = default;
  // A new file, write-only (O_CREAT | O_EXCL): fails if `path` exists.
  virtual int create(const std::filesystem::path& path, int& fd) = 0;
  // Writes some of `data` (at least one byte on success), setting `written`.
  virtual int write(int fd, std::string_view data, std::size_t& written) = 0;
  virtual int sync(int fd) = 0;  // fsync
  virtual int close(int fd) = 0;
  virtual int link(const std::filesystem::path& existing, const std::filesystem::path& new_name) = 0;
  virtual int rename(const std::filesystem::path& from, const std::filesystem::path& to) = 0;
  virtual int remove(const std::filesystem::path& path) = 0;      // unlink
  virtual int sync_folder(const std::filesystem::path& dir) = 0;  // open, fsync, close
  // 0 when `path` is absent or a regular file (or a link to one), else why not.
  virtual int check_target(const std::filesystem::path& path) = 0;
};

// The operating system's calls (POSIX).
[[nodiscard]] FileSystemCalls& posix_file_system();

class Publication {
 public:
  // Files go to `folder` (which must exist); `warnings` hears of what is left
  // over after a successful commit (a previous file's backup that could not
  // be removed).
  explicit Publication(std::filesystem::path folder, std::ostream& warnings,
                       FileSystemCalls& calls = posix_file_system());

  // A file NAME (no folder part) with its bytes. Files are renamed into
  // place in the order they were added. Throws std::invalid_argument on a
  // name with a '/', an empty name or one added twice.
  void add(const std::string& name, std::string content);

  // Publishes every file added, or none. On failure throws OutputError
  // naming the file and the OS error, having restored the previous files and
  // removed its temporaries; should the restoring itself fail, the message
  // names the files that hold this run's version and what was left over.
  void commit();

 private:
  std::filesystem::path folder_;
  std::ostream& warnings_;
  FileSystemCalls& calls_;
  std::vector<std::pair<std::string, std::string>> files_;
};

}  // namespace odeval::output

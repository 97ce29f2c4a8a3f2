#include <odeval/output/publication.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <ostream>
#include <random>
#include <system_error>
#include <utility>

namespace odeval::output {

namespace fs = std::filesystem;

namespace {

class PosixCalls final : public FileSystemCalls {
 public:
  int create(const fs::path& path, int& fd) override {
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    return fd < 0 ? errno : 0;
  }
  int write(int fd, std::string_view data, std::size_t& written) override {
    for (;;) {
      const ssize_t n = ::write(fd, data.data(), data.size());
      if (n >= 0) {
        written = static_cast<std::size_t>(n);
        return 0;
      }
      if (errno != EINTR) return errno;
    }
  }
  int sync(int fd) override { return ::fsync(fd) == 0 ? 0 : errno; }
  // Not retried on EINTR: Linux releases the descriptor whatever close returns.
  int close(int fd) override { return ::close(fd) == 0 ? 0 : errno; }
  int link(const fs::path& existing, const fs::path& new_name) override {
    return ::link(existing.c_str(), new_name.c_str()) == 0 ? 0 : errno;
  }
  int rename(const fs::path& from, const fs::path& to) override {
    return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
  }
  int remove(const fs::path& path) override { return ::unlink(path.c_str()) == 0 ? 0 : errno; }
  int sync_folder(const fs::path& dir) override {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return errno;
    const int result = ::fsync(fd) == 0 ? 0 : errno;
    ::close(fd);
    return result;
  }
  int check_target(const fs::path& path) override {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return errno == ENOENT ? 0 : errno;
    if (S_ISREG(st.st_mode)) return 0;
    return S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
  }
};

std::string os_error(int err) { return std::generic_category().message(err); }

// A file system that cannot sync says so with EINVAL or ENOTSUP: there is
// nothing to wait for, and that is no reason to give up the publication.
bool synced(int err) {
#if ENOTSUP != EOPNOTSUPP
  if (err == ENOTSUP) return true;
#endif
  return err == 0 || err == EINVAL || err == EOPNOTSUPP;
}

// What link(2) says on a file system without hard links (FAT), or when the
// kernel refuses one (fs.protected_hardlinks): the previous file is then
// renamed aside instead.
bool no_hard_links(int err) { return err == EPERM || err == EOPNOTSUPP || err == ENOSYS || err == EMLINK; }

std::string random_tag() {
  std::random_device rd;
  const std::uint64_t v = (std::uint64_t{rd()} << 32) ^ rd();
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string tag(16, '0');
  for (int i = 0; i < 16; ++i) tag[static_cast<std::size_t>(i)] = kDigits[(v >> (4 * i)) & 15];
  return tag;
}

// How the previous version of a target is kept until the new one is in place
// for good: a second name (a hard link) while the target stays in place, or
// the target itself renamed aside just before its replacement.
enum class Keep { nothing, link, move };

struct Staged {
  fs::path target, temporary, backup;
  Keep keep = Keep::nothing;
  bool temporary_exists = false;
  bool backup_exists = false;  // backup names the previous version
  bool moved_aside = false;    // the target is renamed to backup, the new version not yet in place
  bool in_place = false;       // the temporary is renamed to target
};

struct Failure {
  fs::path file;
  int err;
  const char* step;
};

void check(int err, const fs::path& file, const char* step) {
  if (err != 0) throw Failure{file, err, step};
}

// Closes on unwinding; close() reports the result on the way that succeeds.
class Descriptor {
 public:
  Descriptor(FileSystemCalls& calls, int fd) : calls_(calls), fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) (void)calls_.close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }
  int close() { return calls_.close(std::exchange(fd_, -1)); }

 private:
  FileSystemCalls& calls_;
  int fd_;
};

void write_temporary(FileSystemCalls& calls, Staged& s, std::string_view content) {
  int fd = -1;
  check(calls.create(s.temporary, fd), s.target, "creating its temporary file");
  s.temporary_exists = true;
  Descriptor file(calls, fd);
  while (!content.empty()) {
    std::size_t written = 0;
    check(calls.write(file.get(), content, written), s.target, "writing it");
    if (written == 0) throw Failure{s.target, EIO, "writing it (no progress)"};
    content.remove_prefix(std::min(written, content.size()));
  }
  if (const int err = calls.sync(file.get()); !synced(err)) throw Failure{s.target, err, "syncing it"};
  check(file.close(), s.target, "closing it");
}

void keep_previous(FileSystemCalls& calls, Staged& s) {
  const int err = calls.link(s.target, s.backup);
  if (err == 0) {
    s.keep = Keep::link;
    s.backup_exists = true;
  } else if (no_hard_links(err)) {
    s.keep = Keep::move;
  } else if (err != ENOENT) {  // ENOENT: no previous version
    throw Failure{s.target, err, "keeping its previous version"};
  }
}

void put_in_place(FileSystemCalls& calls, Staged& s) {
  if (s.keep == Keep::move) {
    const int err = calls.rename(s.target, s.backup);
    if (err == 0) {
      s.backup_exists = s.moved_aside = true;
    } else if (err != ENOENT) {
      throw Failure{s.target, err, "moving its previous version aside"};
    }
  }
  check(calls.rename(s.temporary, s.target), s.target, "renaming it into place");
  s.temporary_exists = s.moved_aside = false;
  s.in_place = true;
}

void sync_folder(FileSystemCalls& calls, const fs::path& folder) {
  if (const int err = calls.sync_folder(folder); !synced(err)) throw Failure{folder, err, "syncing the folder"};
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

// Puts every previous version back and removes every temporary, in reverse
// order; returns what the folder holds afterwards, for the message.
std::string undo(FileSystemCalls& calls, std::vector<Staged>& staged, const fs::path& folder) {
  std::vector<std::string> mixed, left;
  for (auto it = staged.rbegin(); it != staged.rend(); ++it) {
    Staged& s = *it;
    if (s.in_place || s.moved_aside) {
      const int err = s.backup_exists ? calls.rename(s.backup, s.target) : calls.remove(s.target);
      if (err == 0) {
        s.in_place = s.moved_aside = s.backup_exists = false;
      } else if (s.in_place) {
        mixed.push_back(s.target.string() + " holds this run's version (" + os_error(err) + " restoring it; " +
                        (s.backup_exists ? "the previous one is " + s.backup.string() : "it is new") + ")");
      } else {
        mixed.push_back(s.target.string() + " is absent (" + os_error(err) + " restoring it; the previous one is " +
                        s.backup.string() + ")");
      }
    }
    if (s.temporary_exists) {
      if (const int err = calls.remove(s.temporary); err != 0) {
        left.push_back(s.temporary.string() + " (" + os_error(err) + ")");
      }
    }
    if (s.backup_exists && s.keep == Keep::link && !s.in_place) {  // a second name of a file still in place
      if (const int err = calls.remove(s.backup); err != 0)
        left.push_back(s.backup.string() + " (" + os_error(err) + ")");
    }
  }
  const int synced_err = calls.sync_folder(folder);
  std::string out;
  if (mixed.empty()) {
    out = "; nothing was published: the files in " + folder.string() + " are as they were";
  } else {
    out = "; restoring the previous files failed, so " + folder.string() + " holds files of two runs: " + join(mixed);
  }
  if (!left.empty()) out += "; left over: " + join(left);
  if (!synced(synced_err)) out += "; the folder could not be synced afterwards (" + os_error(synced_err) + ")";
  return out;
}

}  // namespace

FileSystemCalls& posix_file_system() {
  static PosixCalls calls;  // stateless
  return calls;
}

Publication::Publication(fs::path folder, std::ostream& warnings, FileSystemCalls& calls)
    : folder_(std::move(folder)), warnings_(warnings), calls_(calls) {
  if (folder_.empty()) folder_ = ".";
}

void Publication::add(const std::string& name, std::string content) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw std::invalid_argument("publication: '" + name + "' is not a file name");
  }
  for (const auto& f : files_) {
    if (f.first == name) throw std::invalid_argument("publication: " + name + " added twice");
  }
  files_.emplace_back(name, std::move(content));
}

void Publication::commit() {
  const std::string tag = random_tag();
  std::vector<Staged> staged;
  for (const auto& [name, content] : files_) {
    staged.push_back(
        {folder_ / name, folder_ / ("." + name + "." + tag + ".tmp"), folder_ / ("." + name + "." + tag + ".old")});
  }
  try {
    for (const Staged& s : staged) check(calls_.check_target(s.target), s.target, "checking the target");
    for (std::size_t i = 0; i < staged.size(); ++i) write_temporary(calls_, staged[i], files_[i].second);
    for (Staged& s : staged) keep_previous(calls_, s);
    sync_folder(calls_, folder_);  // the temporaries and the previous versions' second names are durable
    for (Staged& s : staged) put_in_place(calls_, s);
    sync_folder(calls_, folder_);  // the commit point: every rename is durable
  } catch (const Failure& f) {
    const std::string outcome = undo(calls_, staged, folder_);
    throw OutputError("cannot write " + f.file.string() + ": " + os_error(f.err) + " (" + f.step + ")" + outcome);
  } catch (...) {  // no memory, say: the folder is put back all the same
    (void)undo(calls_, staged, folder_);
    throw;
  }
  for (Staged& s : staged) {
    if (!s.backup_exists) continue;
    if (const int err = calls_.remove(s.backup); err != 0) {
      warnings_ << "odeval: warning: " << s.target.string() << " is published, but its previous version "
                << s.backup.string() << " could not be removed (" << os_error(err) << ")\n";
    }
  }
  files_.clear();
}

}  // namespace odeval::output

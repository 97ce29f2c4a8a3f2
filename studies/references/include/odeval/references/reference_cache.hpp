#pragma once
// Solved references on disk, so that a repeated study does no reference work.
//
// One file per key (reference_key.hpp) in DIR/references/, named by the
// key's SHA-256. A file holds the full key text, the reference exactly as
// solved (output times and states as IEEE-754 doubles, bit for bit; the
// solver's statistics, settings and tolerance; its measured error and how;
// or the failure) and a SHA-256 of all that. Loading compares the stored key
// with the requested one and checks the checksum, so a hash collision, a
// truncated or a corrupt file is a miss (with a warning), never a wrong
// reference. Files are written atomically (a temporary file in the same
// folder, renamed into place): processes that store the same entry at once
// (shards of one sweep) each rename a complete file, and any one of them wins.
//
// Failed references are stored too: a solver's failure (CV_TOO_MUCH_WORK at
// the time reached) is as deterministic a function of the key as a solution,
// and recomputing it would cost as much to reach the same flag.

#include <odeval/references/problem_reference.hpp>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace odeval::references {

class ReferenceCache {
 public:
  // Uses `dir` (created on the first store).
  explicit ReferenceCache(std::filesystem::path dir);

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  // The file that holds the entry for `key_text`.
  [[nodiscard]] std::filesystem::path entry_path(const std::string& key_text) const;

  // The stored reference, or nullopt: no entry (silently), or an entry that
  // is unreadable, corrupt, truncated or holds another key (with a line on
  // `warnings` naming the file and what was wrong).
  [[nodiscard]] std::optional<ProblemReference> load(const std::string& key_text, std::ostream& warnings) const;

  // Stores `reference` under `key_text`; on failure (unwritable folder, full
  // disk) says so on `warnings` and returns false: the study goes on.
  bool store(const std::string& key_text, const ProblemReference& reference, std::ostream& warnings) const;

 private:
  std::filesystem::path dir_;
};

// The default cache folder: $XDG_CACHE_HOME/odeval, else $HOME/.cache/odeval
// (the XDG base-directory rule: a relative or empty XDG_CACHE_HOME is
// ignored); nullopt when neither is usable. Takes the variables' values
// (nullptr: unset) so that it stays a pure function.
[[nodiscard]] std::optional<std::filesystem::path> default_reference_cache_dir(const char* xdg_cache_home,
                                                                               const char* home);

}  // namespace odeval::references

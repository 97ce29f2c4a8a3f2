#pragma once
// A progress bar on stderr (cases done of total, elapsed, ETA), drawn only
// when stderr is a terminal and the user did not ask for quiet.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace odeval::execution {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance();  // one case done; thread-safe

  // True when stderr is a terminal.
  static bool stderr_is_terminal();

 private:
  void draw();
  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace odeval::execution

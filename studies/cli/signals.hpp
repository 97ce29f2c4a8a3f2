#pragma once
// Ctrl-C and SIGTERM during a command. SIGINT and SIGTERM are blocked in
// every thread (the mask is inherited by the threads started later, so the
// watcher must exist before any of them) and a watcher thread takes them with
// sigwait(): no handler runs inside a worker's write or allocation, and a
// signal only requests a stop on a std::stop_source. The studies poll its
// token (RunControl::stop) and end with odeval::Interrupted; main says what
// was kept and exits with 128 + the signal's number. A second signal takes
// the default action at once (the usual Unix behaviour when a stop is slow).
// A signal the parent left ignored (a background job of a shell script) stays
// ignored.

#include <atomic>
#include <chrono>
#include <csignal>
#include <stop_token>
#include <string>
#include <thread>

namespace odeval::cli {

class SignalWatcher {
 public:
  SignalWatcher();  // call first in main, before any thread starts
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  [[nodiscard]] std::stop_token token() const { return source_.get_token(); }
  // The first signal received (SIGINT or SIGTERM), 0 while none has been.
  [[nodiscard]] int received() const { return signal_.load(std::memory_order_acquire); }
  // When it was received (meaningful once received() != 0).
  [[nodiscard]] std::chrono::steady_clock::time_point received_at() const { return received_at_; }

 private:
  void watch();

  sigset_t watched_{};
  std::stop_source source_;
  std::chrono::steady_clock::time_point received_at_{};  // written before signal_ (release)
  std::atomic<int> signal_{0};
  std::atomic<bool> closing_{false};
  std::thread thread_;
};

// "SIGINT", "SIGTERM", else "signal N".
[[nodiscard]] std::string signal_name(int signal);

}  // namespace odeval::cli

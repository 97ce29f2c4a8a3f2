#include "signals.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace odeval::cli {

namespace {

// Written with write(2): one call, not interleaved with the workers' output
// the way buffered stream pieces can be.
void say(const std::string& text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text.data(), text.size());
  (void)ignored;
}

}  // namespace

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

SignalWatcher::SignalWatcher() {
  sigemptyset(&watched_);
  for (const int s : {SIGINT, SIGTERM}) {
    struct sigaction current {};
    // SIG_IGN inherited from the parent (e.g. `odeval ... &` in a script,
    // whose Ctrl-C must not reach its background jobs) is respected.
    if (sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    sigaddset(&watched_, s);
  }
  pthread_sigmask(SIG_BLOCK, &watched_, nullptr);
  thread_ = std::thread([this] { watch(); });
}

SignalWatcher::~SignalWatcher() {
  closing_.store(true);
  // A signal directed at the watcher thread ends its sigwait(); with nothing
  // watched it never waits, and has returned already.
  if (sigismember(&watched_, SIGINT) == 1) {
    pthread_kill(thread_.native_handle(), SIGINT);
  } else if (sigismember(&watched_, SIGTERM) == 1) {
    pthread_kill(thread_.native_handle(), SIGTERM);
  }
  thread_.join();
}

void SignalWatcher::watch() {
  if (sigisemptyset(&watched_)) return;
  for (;;) {
    int s = 0;
    if (sigwait(&watched_, &s) != 0) continue;
    if (closing_.load()) return;
    if (signal_.load(std::memory_order_acquire) == 0) {
      received_at_ = std::chrono::steady_clock::now();
      signal_.store(s, std::memory_order_release);
      source_.request_stop();
      say("odeval: " + signal_name(s) + ": stopping (again to quit at once)\n");
      continue;
    }
    // The second one: the default action, now. Unblocked in this thread
    // only, the re-raised signal is delivered here and ends the process the
    // way a shell expects of a killed program.
    std::signal(s, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, s);
    pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    raise(s);
    std::_Exit(128 + s);  // not reached
  }
}

}  // namespace odeval::cli

#pragma once
// Runs independent cases on a fixed number of threads. Each result lands in
// its own slot, so the output order (and every table) is the same whatever
// the number of threads.

#include <odeval/execution/interrupt.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace odeval::execution {

// Calls work(i) for i in [0, n) on `jobs` threads (jobs <= 1: inline).
// The first exception thrown by any case is rethrown after all threads stop.
// A triggered `stop` hands out no further case (the cases running see the
// token themselves) and ends the loop with Interrupted, unless a case threw
// something else first.
inline void parallel_for(std::size_t n, unsigned jobs, const std::stop_token& stop,
                         const std::function<void(std::size_t)>& work) {
  if (jobs <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      throw_if_interrupted(stop);
      work(i);
    }
    throw_if_interrupted(stop);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !stop.stop_requested(); i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // stop handing out cases
      }
    }
  };
  std::vector<std::thread> pool;
  const unsigned count = static_cast<unsigned>(std::min<std::size_t>(jobs, n));
  for (unsigned t = 0; t < count; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  throw_if_interrupted(stop);
}

inline void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& work) {
  parallel_for(n, jobs, std::stop_token{}, work);
}

// Runs prepare(k) for k in [0, prepares) and work(n) for n in [0, works)
// on `jobs` threads with no barrier between the two: work(n) waits for
// prepare(needs(n)) only (needs(n) >= prepares: for nothing). Where one
// preparation is slow (a stiff problem's reference solve) the other threads
// go on with the works whose preparation is done instead of idling. The
// preparations are handed out first, so a work only ever waits for one that
// is running. A work whose preparation threw does not run; the exception
// ends the loop as in parallel_for.
inline void parallel_for_after(std::size_t prepares, std::size_t works, unsigned jobs, const std::stop_token& stop,
                               const std::function<void(std::size_t)>& prepare,
                               const std::function<std::size_t(std::size_t)>& needs,
                               const std::function<void(std::size_t)>& work) {
  enum class Outcome : unsigned char { pending, done, failed };
  std::vector<Outcome> outcome(prepares, Outcome::pending);
  std::mutex mutex;
  std::condition_variable_any finished;
  parallel_for(prepares + works, jobs, stop, [&](std::size_t i) {
    if (i < prepares) {
      // Published however prepare ends, so that no work waits forever.
      struct Publish {
        std::size_t k;
        Outcome result = Outcome::failed;
        std::vector<Outcome>& outcome;
        std::mutex& mutex;
        std::condition_variable_any& finished;
        ~Publish() {
          {
            std::lock_guard lock(mutex);
            outcome[k] = result;
          }
          finished.notify_all();
        }
      } publish{i, Outcome::failed, outcome, mutex, finished};
      prepare(i);
      publish.result = Outcome::done;
      return;
    }
    const std::size_t n = i - prepares;
    if (const std::size_t k = needs(n); k < prepares) {
      std::unique_lock lock(mutex);
      if (!finished.wait(lock, stop, [&] { return outcome[k] != Outcome::pending; })) throw_if_interrupted(stop);
      if (outcome[k] == Outcome::failed) return;
    }
    work(n);
  });
}

inline unsigned default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace odeval::execution

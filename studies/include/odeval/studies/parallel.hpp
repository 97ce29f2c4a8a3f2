#pragma once
// Runs independent cases on a fixed number of threads. Each result lands in
// its own slot, so the output order (and every table) is the same whatever
// the number of threads.

#include <odeval/studies/interrupt.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace odeval {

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

inline unsigned default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace odeval

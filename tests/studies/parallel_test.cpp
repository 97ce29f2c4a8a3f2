// parallel_for_after: works wait for their own preparation only, never for a
// barrier after all of them, and never run after a failed one.
#include <odeval/execution/parallel.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace odeval {

using execution::parallel_for_after;
namespace {

// Work n needs preparation needs[n]; every work must see its preparation's
// value, on one thread (in order) and on three.
TEST(ParallelForAfter, EveryWorkRunsOnceAfterItsOwnPreparation) {
  const std::vector<std::size_t> needs = {2, 0, 1, 2, 5, 0, 1, 5};  // 5: none (there are 3)
  for (const unsigned jobs : {1u, 3u}) {
    SCOPED_TRACE(jobs);
    std::vector<std::atomic<int>> prepared(3);
    std::vector<int> seen(needs.size(), -1);
    std::vector<std::atomic<int>> runs(needs.size());
    parallel_for_after(
        3, needs.size(), jobs, std::stop_token{}, [&](std::size_t k) { prepared[k] = static_cast<int>(10 + k); },
        [&](std::size_t n) { return needs[n]; },
        [&](std::size_t n) {
          ++runs[n];
          seen[n] = needs[n] < 3 ? prepared[needs[n]].load() : 0;
        });
    for (std::size_t n = 0; n < needs.size(); ++n) {
      EXPECT_EQ(runs[n], 1) << n;
      EXPECT_EQ(seen[n], needs[n] < 3 ? static_cast<int>(10 + needs[n]) : 0) << n;
    }
  }
}

// Preparation 0 cannot finish until work 0, which needs preparation 1 only,
// has run: with a barrier after the preparations this would never end. The
// wait is bounded (10 s) so that a regression fails instead of hanging; it
// is a hang detector, not a timing target.
TEST(ParallelForAfter, AWorkStartsWhileAnotherPreparationIsStillRunning) {
  std::mutex mutex;
  std::condition_variable done;
  bool work_ran = false;
  bool prepare_saw_work = false;
  parallel_for_after(
      2, 2, 2, std::stop_token{},
      [&](std::size_t k) {
        if (k != 0) return;
        std::unique_lock lock(mutex);
        prepare_saw_work = done.wait_for(lock, std::chrono::seconds(10), [&] { return work_ran; });
      },
      [](std::size_t n) { return n == 0 ? std::size_t{1} : std::size_t{0}; },
      [&](std::size_t n) {
        if (n != 0) return;
        {
          std::lock_guard lock(mutex);
          work_ran = true;
        }
        done.notify_all();
      });
  EXPECT_TRUE(prepare_saw_work);
}

TEST(ParallelForAfter, WorksOfAFailedPreparationDoNotRunAndItsErrorIsRethrown) {
  for (const unsigned jobs : {1u, 2u}) {
    SCOPED_TRACE(jobs);
    std::atomic<int> ran_after_failure{0};
    EXPECT_THROW(parallel_for_after(
                     2, 4, jobs, std::stop_token{},
                     [](std::size_t k) {
                       if (k == 1) throw std::runtime_error("reference failed");
                     },
                     [](std::size_t n) { return n % 2; },
                     [&](std::size_t n) {
                       if (n % 2 == 1) ++ran_after_failure;
                     }),
                 std::runtime_error);
    EXPECT_EQ(ran_after_failure, 0);
  }
}

}  // namespace
}  // namespace odeval

#pragma once
// The typical duration of a repeated operation, measured on a sample of its
// calls: all of the first kSamples, then every 2nd, 4th, ... (when the
// samples fill, every other one is dropped and the stride doubles), so that
// the samples spread over the whole run and timing costs little on a long
// one. typical() is their median: a call during which the thread was
// descheduled (milliseconds, against the nanoseconds of a small system's
// force evaluation) is an outlier that a sum or a mean would take whole.
// Allocates nothing.

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace odeval {

class SampledTimer {
 public:
  static constexpr std::size_t kSamples = 64;

  // Runs f(), timing it if this call is in the sample; returns f()'s result.
  template <class F>
  decltype(auto) run(F&& f) {
    if (calls_++ % stride_ != 0) return f();
    const Clock::time_point start = Clock::now();
    struct Record {
      SampledTimer& timer;
      Clock::time_point start;
      ~Record() { timer.add(std::chrono::duration<double>(Clock::now() - start).count()); }
    } record{*this, start};
    return f();
  }

  [[nodiscard]] std::uint64_t calls() const { return calls_; }

  // The median of the sampled durations in seconds; 0 before any call.
  [[nodiscard]] double typical() const {
    if (size_ == 0) return 0;
    std::array<double, kSamples> sorted = samples_;
    const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(size_ / 2);
    std::nth_element(sorted.begin(), middle, sorted.begin() + static_cast<std::ptrdiff_t>(size_));
    return *middle;
  }

 private:
  using Clock = std::chrono::steady_clock;
  void add(double seconds) {
    if (size_ == kSamples) {
      for (std::size_t k = 0; k < kSamples / 2; ++k) samples_[k] = samples_[2 * k];
      size_ = kSamples / 2;
      stride_ *= 2;
    }
    samples_[size_++] = seconds;
  }
  std::array<double, kSamples> samples_{};
  std::size_t size_ = 0;
  std::uint64_t calls_ = 0;
  std::uint64_t stride_ = 1;
};

}  // namespace odeval

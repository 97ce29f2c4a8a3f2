#pragma once
// What every benchmark reports, in the same units, so that table.py can put
// the core, the raw loop and the libraries side by side. One benchmark
// iteration is one step of size h.
//   particle_step   seconds per particle and step
//   particle_eval   seconds per particle and force (right-hand side) evaluation
//   evals_per_step  force evaluations per step

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

namespace odeval::bench {

// Every benchmark restarts from the initial state after this many steps
// (inside the timed loop: one copy of the state, a small fraction of a step),
// so that no method runs long enough to leave the regime of the others, and
// explicit Euler, unstable at every h, never overflows.
inline constexpr std::int64_t kStepsBetweenRestarts = 64;

inline void report_particle_costs(benchmark::State& state, std::size_t particles, std::uint64_t evaluations) {
  using benchmark::Counter;
  const auto n = static_cast<double>(particles);
  state.counters["particle_step"] = Counter(n, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["particle_eval"] = Counter(n * static_cast<double>(evaluations), Counter::kIsRate | Counter::kInvert);
  state.counters["evals_per_step"] = Counter(static_cast<double>(evaluations), Counter::kAvgIterations);
}

}  // namespace odeval::bench

#pragma once
// What every study takes: the problems, the integrators (built-in ones by
// name, or any factory: a test's deliberately wrong integrator, a user's own)
// and how to run.

#include <odeval/core/integrator_catalog.hpp>
#include <odeval/problems/problem.hpp>

#include <memory>
#include <stop_token>
#include <string>
#include <vector>

namespace odeval::references {
class ReferenceSource;  // odeval/references/reference_source.hpp: the room above, which needs RunControl
}  // namespace odeval::references

namespace odeval::execution {

struct IntegratorChoice {
  std::string name;
  IntegratorFactory make;
  // The same method in float, where it exists (the explicit built-in methods
  // and xpbd; empty for the implicit methods and plugins): the convergence
  // study's float runs step with it.
  BasicIntegratorFactory<float> make_float{};
  // The same method in long double, where it exists (the explicit built-in
  // methods): the convergence study reruns its finest points with it to see
  // whether double's rounding limits them.
  BasicIntegratorFactory<long double> make_long_double{};
};

// A built-in method by name, with parameters where it takes them
// ("xpbd:substeps=8,iterations=1"); the choice carries the canonical name.
// Throws std::invalid_argument naming the input and listing what is valid.
[[nodiscard]] IntegratorChoice builtin_integrator(const std::string& name);
// Every built-in method at its defaults, and the settings studied beside
// them (xpbd: 10 substeps of 1 iteration).
[[nodiscard]] std::vector<IntegratorChoice> all_builtin_integrators();

struct RunControl {
  unsigned jobs = 1;
  bool progress = false;  // draw a progress bar on stderr
  // Deterministic slice of the cases: case c runs when c % shard_count == shard_index.
  unsigned shard_index = 0;
  unsigned shard_count = 1;
  // Where the studies get their references (solved once per key, cached on
  // disk); empty: each study solves its own, uncounted and uncached.
  std::shared_ptr<references::ReferenceSource> references = nullptr;
  // A triggered stop ends the run within a step, a reference RHS evaluation
  // or a case: the runner throws Interrupted and returns no partial result.
  std::stop_token stop{};
};

[[nodiscard]] inline bool in_shard(const RunControl& rc, std::size_t case_index) {
  return case_index % rc.shard_count == rc.shard_index;
}

}  // namespace odeval::execution

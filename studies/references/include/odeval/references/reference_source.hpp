#pragma once
// Where a study gets its references: solved once per key within a run
// (shared by every integrator, dt and thread that asks for it), loaded from
// the on-disk cache when an entry exists, and counted, so that a command can
// say how many it solved and how many came from the cache.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/references/reference_cache.hpp>
#include <odeval/references/reference_key.hpp>

#include <atomic>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace odeval::references {

class ReferenceSource {
 public:
  // `cache` empty: no disk cache (--no-cache). An untrusted build (see
  // BuildIdentity::trusted) turns the cache off with a warning.
  // `cvode_vector`: the N_Vector of every request that names none
  // (ReferenceRequest::vector; empty: the reference library's default).
  ReferenceSource(std::optional<ReferenceCache> cache, BuildIdentity build, std::ostream& warnings,
                  std::string cvode_vector = {});
  ReferenceSource(const ReferenceSource&) = delete;
  ReferenceSource& operator=(const ReferenceSource&) = delete;

  // The reference of `request` on `p` at `times`; thread-safe. Throws what
  // solve_problem_reference throws (an unknown reference name; Interrupted
  // when `stop` is triggered: nothing is cached, and a later request solves
  // again).
  [[nodiscard]] ProblemReference get(const Problem& p, const std::vector<Real>& times, const ReferenceRequest& request,
                                     std::stop_token stop = {});

  [[nodiscard]] long solves() const { return solves_; }          // references computed by this run
  [[nodiscard]] long cache_hits() const { return cache_hits_; }  // references loaded from the cache
  // "DIR", or why there is no cache.
  [[nodiscard]] const std::string& cache_description() const { return description_; }

 private:
  ProblemReference solve_or_load(const Problem& p, const std::vector<Real>& times, const ReferenceRequest& request,
                                 const std::string& key_text, const std::stop_token& stop);

  std::optional<ReferenceCache> cache_;
  BuildIdentity build_;
  std::ostream& warnings_;
  std::string description_;
  std::string cvode_vector_;
  std::atomic<long> solves_{0};
  std::atomic<long> cache_hits_{0};
  std::mutex mutex_;
  std::map<std::string, std::shared_future<ProblemReference>> solved_;  // by key hash, this run
};

// The reference through `control.references` when the run has a source,
// else solved directly.
[[nodiscard]] ProblemReference solve_reference(const execution::RunControl& control, const Problem& p,
                                               const std::vector<Real>& times, const ReferenceRequest& request);

}  // namespace odeval::references

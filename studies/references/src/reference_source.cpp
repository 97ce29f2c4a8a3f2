#include <odeval/output/sha256.hpp>
#include <odeval/references/reference_source.hpp>

namespace odeval::references {

using execution::RunControl;
using output::sha256_hex;

ReferenceSource::ReferenceSource(std::optional<ReferenceCache> cache, BuildIdentity build, std::ostream& warnings,
                                 std::string cvode_vector)
    : cache_(std::move(cache)), build_(std::move(build)), warnings_(warnings), cvode_vector_(std::move(cvode_vector)) {
  if (cache_ && !build_.trusted()) {
    warnings_ << "odeval: warning: reference cache off: this build cannot tell its code from other code (git "
                 "revision '"
              << build_.revision << "', uncommitted change '" << build_.tree_hash << "')\n";
    cache_.reset();
    description_ = "off (untrusted build revision)";
  } else {
    description_ = cache_ ? cache_->dir().string() : "off";
  }
}

ProblemReference ReferenceSource::solve_or_load(const Problem& p, const std::vector<Real>& times,
                                                const ReferenceRequest& request, const std::string& key_text,
                                                const std::stop_token& stop) {
  if (cache_) {
    if (auto cached = cache_->load(key_text, warnings_)) {
      ++cache_hits_;
      cached->problem = p.name;  // the key holds the problem, the entry not its name
      return std::move(*cached);
    }
  }
  ProblemReference ref = solve_problem_reference(p, times, request, stop);
  ++solves_;
  if (cache_) cache_->store(key_text, ref, warnings_);
  return ref;
}

ProblemReference ReferenceSource::get(const Problem& p, const std::vector<Real>& times, const ReferenceRequest& asked,
                                      std::stop_token stop) {
  ReferenceRequest request = asked;
  if (request.vector.empty()) request.vector = cvode_vector_;
  const std::optional<std::string> key_text = reference_key_text(p, times, request, build_);
  if (!key_text) {
    // Not describable completely (a force no scene can express): never
    // cached, never shared.
    ProblemReference ref = solve_problem_reference(p, times, request, stop);
    ++solves_;
    return ref;
  }
  const std::string hash = sha256_hex(*key_text);
  std::promise<ProblemReference> promise;
  std::shared_future<ProblemReference> result;
  bool mine = false;
  {
    std::lock_guard lock(mutex_);
    auto [it, fresh] = solved_.try_emplace(hash);
    if (fresh) {
      it->second = promise.get_future().share();
      mine = true;
    }
    result = it->second;
  }
  if (mine) {
    // Whoever asked first computes; the others wait for its result.
    try {
      promise.set_value(solve_or_load(p, times, request, *key_text, stop));
    } catch (const Interrupted&) {
      // Those waiting are interrupted too; the entry goes, so that a later
      // request (with a fresh stop token) solves it again.
      promise.set_exception(std::current_exception());
      std::lock_guard lock(mutex_);
      solved_.erase(hash);
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return result.get();
}

ProblemReference solve_reference(const RunControl& control, const Problem& p, const std::vector<Real>& times,
                                 const ReferenceRequest& request) {
  if (control.references) return control.references->get(p, times, request, control.stop);
  return solve_problem_reference(p, times, request, control.stop);
}

}  // namespace odeval::references

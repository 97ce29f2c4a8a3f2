// The closed-form reference: evaluates an ExactSolution at every output time.
// It ignores the system (the exact solution already encodes it) and checks the
// initial state only for its size against the solution at t0.

#include <odeval/reference/reference.hpp>

#include "common.hpp"

#include <stdexcept>

namespace odeval {

namespace {

class ClosedFormReference final : public Reference {
 public:
  explicit ClosedFormReference(ExactSolution exact) : exact_(std::move(exact)) {
    if (!exact_) throw std::invalid_argument("closed-form reference: empty exact solution");
  }

  [[nodiscard]] std::string name() const override { return "closed-form"; }

  [[nodiscard]] ReferenceSolution solve(const ParticleSystem& system, const State& initial, Real t0,
                                        std::span<const Real> times) const override {
    detail::check_initial_state(system, initial);
    detail::check_output_times(t0, times);
    ReferenceSolution out;
    out.times.assign(times.begin(), times.end());
    out.states.reserve(times.size());
    for (const Real t : times) {
      State s = exact_(t);
      if (s.size() != initial.size()) {
        throw std::invalid_argument("closed-form reference: the exact solution has " + std::to_string(s.size()) +
                                    " particles, the initial state " + std::to_string(initial.size()));
      }
      out.states.push_back(std::move(s));
    }
    out.settings = "closed form";
    return out;
  }

 private:
  ExactSolution exact_;
};

}  // namespace

std::unique_ptr<Reference> make_closed_form_reference(ExactSolution exact) {
  return std::make_unique<ClosedFormReference>(std::move(exact));
}

}  // namespace odeval

#include "common.hpp"

#include <cmath>
#include <stdexcept>

namespace odeval::detail {

std::string tolerance_text(Real rtol, Real atol, const ReferenceOptions& options, long max_steps) {
  return ", rtol " + number_text(rtol) + ", atol " + number_text(atol) +
         " x (L = " + number_text(options.length_scale) + ", V = " + number_text(options.velocity_scale) + "), max " +
         std::to_string(max_steps) + " steps per output";
}

void check_output_times(Real t0, std::span<const Real> times) {
  if (!std::isfinite(t0)) throw std::invalid_argument("reference: t0 must be finite");
  Real previous = t0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const Real t = times[k];
    // The first output may be t0 itself (the initial state); every later one
    // must move forward.
    const bool ok = std::isfinite(t) && (k == 0 ? t >= t0 : t > previous);
    if (!ok) {
      throw std::invalid_argument(
          "reference: output time " + std::to_string(k) + " (" + number_text(t) + ") must be finite and " +
          (k == 0 ? ">= t0 (" + number_text(t0) + ")" : "> the previous one (" + number_text(previous) + ")"));
    }
    previous = t;
  }
}

void check_initial_state(const ParticleSystem& system, const State& initial) {
  if (initial.size() != system.size()) {
    throw std::invalid_argument("reference: initial state has " + std::to_string(initial.size()) +
                                " particles, the system " + std::to_string(system.size()));
  }
  if (!initial.all_finite()) throw std::invalid_argument("reference: initial state is not finite");
}

void check_common_options(const ReferenceOptions& options, std::string_view reference) {
  const std::string who(reference);
  auto positive_or_zero = [](Real x) { return std::isfinite(x) && x >= 0; };
  if (!positive_or_zero(options.relative_tolerance)) {
    throw std::invalid_argument(who + ": relative tolerance must be finite and >= 0 (0: default), got " +
                                number_text(options.relative_tolerance));
  }
  if (!positive_or_zero(options.absolute_tolerance)) {
    throw std::invalid_argument(who + ": absolute tolerance must be finite and >= 0 (0: default), got " +
                                number_text(options.absolute_tolerance));
  }
  if (!(std::isfinite(options.length_scale) && options.length_scale > 0) ||
      !(std::isfinite(options.velocity_scale) && options.velocity_scale > 0)) {
    throw std::invalid_argument(who + ": length and velocity scales must be finite and > 0");
  }
  if (options.max_steps < 0) throw std::invalid_argument(who + ": max_steps must be >= 0 (0: default)");
}

std::vector<Real> absolute_tolerance_vector(Index particles, Real atol, const ReferenceOptions& options) {
  const auto n = static_cast<std::size_t>(3 * particles);
  std::vector<Real> result(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    result[i] = atol * options.length_scale;
    result[n + i] = atol * options.velocity_scale;
  }
  return result;
}

}  // namespace odeval::detail

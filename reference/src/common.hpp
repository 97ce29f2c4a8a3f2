#pragma once
// Helpers shared by the reference implementations (private to the library).

#include <odeval/core/number_text.hpp>
#include <odeval/reference/reference.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::detail {

// Throws std::invalid_argument unless the times are finite, times[0] >= t0
// (equal: the initial state is reported) and each later time exceeds the
// previous one.
void check_output_times(Real t0, std::span<const Real> times);

// Throws std::invalid_argument when `initial` does not have one particle per
// particle of `system` or is not finite.
void check_initial_state(const ParticleSystem& system, const State& initial);

// Throws std::invalid_argument on negative or non-finite tolerances, on
// non-positive scales or a negative max_steps. `reference` names the caller.
void check_common_options(const ReferenceOptions& options, std::string_view reference);

// The per-component absolute tolerance on the 6N State layout:
// atol * length_scale for positions, atol * velocity_scale for velocities.
[[nodiscard]] std::vector<Real> absolute_tolerance_vector(Index particles, Real atol, const ReferenceOptions& options);

// ", rtol R, atol A x (L = ..., V = ...), max N steps per output": the
// tolerance part of every numerical reference's settings text.
[[nodiscard]] std::string tolerance_text(Real rtol, Real atol, const ReferenceOptions& options, long max_steps);

}  // namespace odeval::detail

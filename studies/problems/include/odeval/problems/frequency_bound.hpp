#pragma once
// An upper bound on the largest angular frequency of the motion linearised
// about a state: the square root of the largest absolute row sum
// (Gershgorin) of M^{-1/2} (-df/dx) M^{-1/2} over the free particles. Exact
// for a single spring; for a uniform chain it tends to the true 2 sqrt(k/m).

#include <odeval/core/particle_system.hpp>

namespace odeval {

[[nodiscard]] Real max_frequency_bound(const ParticleSystem& system, const State& state, Real t = 0);

}  // namespace odeval

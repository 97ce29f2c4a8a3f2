#pragma once
// The angular frequencies of the motion linearised about a state, computed
// (frequency_bound.hpp gives a cheap upper bound instead).
//
// With K = -df/dx (the analytic position Jacobian, ParticleSystem::add_jacobian)
// restricted to the free particles and M their masses, the small oscillations
// about the state solve M xi'' = -K xi, so w^2 are the eigenvalues of M^{-1} K,
// which are those of the symmetric A = M^{-1/2} K M^{-1/2}. K is symmetric for
// conservative forces. At a state with velocities a damped spring's force
// also depends on positions through its direction, adding to K a part
// proportional to the relative velocity; its non-symmetric part is dropped
// (A is symmetrised). At rest (every built-in stiff problem starts at rest)
// K is the elastic stiffness alone. An eigenvalue below zero
// (a compressed spring's transverse direction, a tidal direction of
// gravitation) is an instability of the linearisation, not an oscillation: it
// is reported as the frequency 0.

#include <odeval/core/particle_system.hpp>

namespace odeval {

enum class SpectrumMethod {
  automatic,  // dense up to kDenseSpectrumLimit free degrees of freedom, else Lanczos
  dense,      // every eigenvalue of A (Eigen's SelfAdjointEigenSolver): O(n^3)
  lanczos,    // the largest eigenvalue only, by Lanczos on the sparse A: O(iterations x nonzeros)
};

// Free degrees of freedom (3 per free particle) up to which `automatic`
// solves densely: a 600 x 600 symmetric eigenvalue problem takes ~0.1 s.
inline constexpr Index kDenseSpectrumLimit = 600;

// sqrt(lambda_max(M^{-1} K)) over the free particles; 0 when no eigenvalue
// is positive or no particle is free. Lanczos stops when the Ritz value's
// residual bound is below 1e-12 of it (relative accuracy ~1e-12 of
// lambda_max, well below what a stability limit needs); throws
// std::runtime_error if it does not within its iteration cap.
[[nodiscard]] Real largest_frequency(const ParticleSystem& system, const State& state, Real t = 0,
                                     SpectrumMethod method = SpectrumMethod::automatic);

// Every frequency, ascending (dense solve; 3 per free particle, eigenvalues
// below zero reported as 0).
[[nodiscard]] VectorX linearised_frequencies(const ParticleSystem& system, const State& state, Real t = 0);

}  // namespace odeval

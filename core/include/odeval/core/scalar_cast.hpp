#pragma once
// A system and a state built in double, evaluated in another scalar: long
// double for the extended-precision references, float for what games run.
//
// Every parameter (masses, stiffnesses, rest lengths, g, G, ...) and every
// coordinate is converted from its double: exactly to long double, rounded to
// nearest to float. The forces keep their formulas; the cloth's stencil
// kernel (GridSprings) becomes the edge list of the same springs
// (SpringNetwork over GridSprings::edges()), which sums each particle's
// springs in another order and so agrees with it to rounding.

#include <odeval/core/particle_system.hpp>

namespace odeval {

// Throws std::invalid_argument naming a force that has no evaluation in T
// (a force defined outside the core).
template <class T>
[[nodiscard]] BasicParticleSystem<T> scalar_cast(const ParticleSystem& system);

template <class T, class S>
[[nodiscard]] BasicState<T> scalar_cast(const BasicState<S>& state) {
  return BasicState<T>(typename Shapes<T>::VectorX(state.data().template cast<T>()));
}

// "float", "double", "long double".
template <class T>
[[nodiscard]] const char* scalar_name();

}  // namespace odeval

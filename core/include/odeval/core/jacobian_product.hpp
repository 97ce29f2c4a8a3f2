#pragma once
// The force Jacobian applied to a vector, matrix-free: what a Krylov solver
// (CVODE's) or an implicit plugin asks for instead of the matrix.

#include <odeval/core/particle_system.hpp>

namespace odeval {

// da = M^-1 (df/dx dx + df/dv dv) at (t, s), block by block as the forces
// emit them: nothing of size N^2, or even of the Jacobian's size, is stored.
// Zero on pinned particles (inverse mass 0). Overwrites da.
void acceleration_jacobian_product(const ParticleSystem& system, Real t, const State& s, ConstPoints dx, ConstPoints dv,
                                   Points da);

}  // namespace odeval

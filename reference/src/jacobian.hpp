#pragma once
// The Jacobian of the first-order system on the 6N State layout (private to
// the library). With X = (x, v), dX/dt = (v, M^-1 F(x, v, t)):
//   d(x')/dx = 0,  d(x')/dv = I,
//   d(v')/dx = M^-1 dF/dx,  d(v')/dv = M^-1 dF/dv,
// and zero rows d(v_i')/. for a pinned particle (inverse mass 0). Row and
// column of component a of particle i: 3 i + a for x, 3 N + 3 i + a for v.

#include <odeval/core/particle_system.hpp>

namespace odeval::detail {

// Calls add(row, column, value) for every entry of the Jacobian's pattern at
// (t, s): the identity block first, then the force blocks as the forces emit
// them (entries of one position may repeat and are to be summed). Pinned rows
// are skipped, so the pattern depends on the system only, not on the state.
template <class Add>
void for_each_jacobian_entry(const ParticleSystem& system, Real t, const State& s, Add&& add) {
  const Index n = system.size();
  const Index offset = 3 * n;
  for (Index r = 0; r < offset; ++r) add(r, offset + r, Real{1});

  class Sink final : public JacobianSink {
   public:
    Sink(const VectorX& inverse_mass, Index offset, Add& add)
        : inverse_mass_(inverse_mass), offset_(offset), add_(add) {}
    void add_position_block(Index row, Index col, const Mat3& dfdx) override { emit(row, 3 * col, dfdx); }
    void add_velocity_block(Index row, Index col, const Mat3& dfdv) override { emit(row, offset_ + 3 * col, dfdv); }

   private:
    void emit(Index particle, Index first_column, const Mat3& block) {
      const Real w = inverse_mass_[particle];
      if (w == 0) return;  // pinned: its velocity never changes
      for (Index b = 0; b < 3; ++b) {
        for (Index a = 0; a < 3; ++a) add_(offset_ + 3 * particle + a, first_column + b, w * block(a, b));
      }
    }
    const VectorX& inverse_mass_;
    Index offset_;
    Add& add_;
  };
  Sink sink(system.inverse_masses(), offset, add);
  system.add_jacobian(t, s, sink);
}

}  // namespace odeval::detail

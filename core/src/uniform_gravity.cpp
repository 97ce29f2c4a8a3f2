#include <odeval/core/forces/uniform_gravity.hpp>

#include "text.hpp"

#include <stdexcept>

namespace odeval {

UniformGravity::UniformGravity(const Vec3& g) : g_(g) {
  if (!g.allFinite()) throw std::invalid_argument("uniform gravity g: expected finite components");
}

std::string UniformGravity::describe() const {
  return "uniform gravity g = (" + detail::number(g_.x()) + ", " + detail::number(g_.y()) + ", " +
         detail::number(g_.z()) + ")";
}

void UniformGravity::accumulate(const ForceInput& in, Points f) const { f.noalias() += g_ * in.mass.transpose(); }

void UniformGravity::accumulate_then_scale(const ForceInput& in, Points f, const VectorX& inverse_mass) const {
  // (f + m g) / m as accumulate and the scaling compute it, in one pass; on
  // plain pointers where f is contiguous (every State), as Eigen addresses a
  // strided view's columns by their run-time stride.
  if (f.outerStride() != 3) {
    for (Index i = 0; i < f.cols(); ++i) f.col(i) = (f.col(i) + g_ * in.mass[i]) * inverse_mass[i];
    return;
  }
  Real* __restrict p = f.data();
  const Real* m = in.mass.data();
  const Real* w = inverse_mass.data();
  const Real g0 = g_.x(), g1 = g_.y(), g2 = g_.z();
  for (Index i = 0; i < f.cols(); ++i, p += 3) {
    p[0] = (p[0] + g0 * m[i]) * w[i];
    p[1] = (p[1] + g1 * m[i]) * w[i];
    p[2] = (p[2] + g2 * m[i]) * w[i];
  }
}

Real UniformGravity::potential_energy(const ForceInput& in) const { return -(g_.transpose() * in.x * in.mass)(0); }

}  // namespace odeval

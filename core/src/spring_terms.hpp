#pragma once
// One damped spring's terms, shared by the forces that hold springs
// (SpringNetwork, GridSprings; core-internal), so that both give the same
// energy, dissipated power and Jacobian of a spring bit for bit. The formulas
// are those of springs.hpp.

#include <odeval/core/force.hpp>
#include <odeval/core/forces/springs.hpp>

#include <algorithm>

namespace odeval::detail {

// The force on end i (f_j is its opposite): the edge loop's formula.
inline Vec3 spring_force(const Spring& s, const ForceInput& in) {
  const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const Real r = d.norm();
  const Vec3 u = d / r;
  // Elongation rate (v_j - v_i) . u: positive while the spring stretches.
  const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(u);
  return (s.stiffness * (r - s.rest_length) + s.damping * rate) * u;
}

// k/2 (r - l)^2.
inline Real spring_potential(const Spring& s, const ForceInput& in) {
  const Real stretch = (in.x.col(s.j) - in.x.col(s.i)).norm() - s.rest_length;
  return Real{0.5} * s.stiffness * stretch * stretch;
}

// nu ((v_j - v_i) . u)^2; exactly 0 without a damper.
inline Real spring_power(const Spring& s, const ForceInput& in) {
  if (s.damping == 0) return 0;
  const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(d) / d.norm();
  return s.damping * rate * rate;
}

// The four blocks of one spring. With d = x_j - x_i, w = v_j - v_i,
// P = I - u u^T, f_i = g(d, w):
//   dg/dd = k [(1 - l/r) I + (l/r) u u^T] + (nu / r) [u w^T P + (w . u) P]
//   dg/dw = nu u u^T
// and d/dx_i = -d/dd, d/dx_j = +d/dd; f_j = -f_i.
inline void add_spring_jacobian(const Spring& s, const ForceInput& in, JacobianSink& sink) {
  const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const Real r = d.norm();
  const Vec3 u = d / r;
  const Mat3 uu = u * u.transpose();
  const Mat3 I = Mat3::Identity();
  // Compressed (r < l), the transverse stiffness k (1 - l / r) is negative:
  // the definite part clamps it at zero and leaves out the damper's
  // position derivative, as cloth codes do.
  const bool definite = sink.definite_part();
  const Real transverse = definite ? std::max(Real{0}, 1 - s.rest_length / r) : 1 - s.rest_length / r;
  Mat3 K = s.stiffness * (transverse * I + (1 - transverse) * uu);
  if (s.damping != 0) {
    const Vec3 w = in.v.col(s.j) - in.v.col(s.i);
    const Mat3 P = I - uu;
    if (!definite) K += (s.damping / r) * (u * (w.transpose() * P) + w.dot(u) * P);
    const Mat3 D = s.damping * uu;
    sink.add_pair_blocks(s.i, s.j, K, &D);
    return;
  }
  sink.add_pair_blocks(s.i, s.j, K, nullptr);
}

}  // namespace odeval::detail

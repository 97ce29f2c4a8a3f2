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
template <class S>
typename Shapes<S>::Vec3 spring_force(const BasicSpring<S>& s, const BasicForceInput<S>& in) {
  using Vec3 = typename Shapes<S>::Vec3;
  const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const S r = d.norm();
  const Vec3 u = d / r;
  // Elongation rate (v_j - v_i) . u: positive while the spring stretches.
  const S rate = (in.v.col(s.j) - in.v.col(s.i)).dot(u);
  return (s.stiffness * (r - s.rest_length) + s.damping * rate) * u;
}

// k/2 (r - l)^2.
template <class S>
S spring_potential(const BasicSpring<S>& s, const BasicForceInput<S>& in) {
  const S stretch = (in.x.col(s.j) - in.x.col(s.i)).norm() - s.rest_length;
  return S{0.5} * s.stiffness * stretch * stretch;
}

// nu ((v_j - v_i) . u)^2; exactly 0 without a damper.
template <class S>
S spring_power(const BasicSpring<S>& s, const BasicForceInput<S>& in) {
  if (s.damping == 0) return 0;
  const typename Shapes<S>::Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const S rate = (in.v.col(s.j) - in.v.col(s.i)).dot(d) / d.norm();
  return s.damping * rate * rate;
}

// The four blocks of one spring. With d = x_j - x_i, w = v_j - v_i,
// P = I - u u^T, f_i = g(d, w):
//   dg/dd = k [(1 - l/r) I + (l/r) u u^T] + (nu / r) [u w^T P + (w . u) P]
//   dg/dw = nu u u^T
// and d/dx_i = -d/dd, d/dx_j = +d/dd; f_j = -f_i.
template <class S>
void add_spring_jacobian(const BasicSpring<S>& s, const BasicForceInput<S>& in, BasicJacobianSink<S>& sink) {
  using Vec3 = typename Shapes<S>::Vec3;
  using Mat3 = typename Shapes<S>::Mat3;
  const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
  const S r = d.norm();
  const Vec3 u = d / r;
  const Mat3 uu = u * u.transpose();
  const Mat3 I = Mat3::Identity();
  // Compressed (r < l), the transverse stiffness k (1 - l / r) is negative:
  // the definite part clamps it at zero and leaves out the damper's
  // position derivative, as cloth codes do.
  const bool definite = sink.definite_part();
  const S transverse = definite ? std::max(S{0}, 1 - s.rest_length / r) : 1 - s.rest_length / r;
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

#pragma once
// Forces between every pair of particles. Each unordered pair {i, j} is
// evaluated once and applied to both bodies with opposite signs (Newton's
// third law): N (N - 1) / 2 evaluations of the pair law per force
// evaluation, and total momentum conserved to roundoff.
//
// A pair law is a small value type with its scalar `Scalar` (S) and, for
// d = x_j - x_i and the masses:
//   Vec3 force(const Vec3& d, S mi, S mj)      the force on i (on j: minus it)
//   S    potential(const Vec3& d, S mi, S mj)  the pair's potential energy
//   Mat3 stiffness(const Vec3& d, S mi, S mj)  d force / d d
// The loops here are the only ones a pairwise force runs, so a test that
// counts a law's calls counts the force's pair evaluations.

#include <odeval/core/force.hpp>

namespace odeval {

template <class Law>
void accumulate_pairs(const Law& law, const BasicForceInput<typename Law::Scalar>& in,
                      typename Shapes<typename Law::Scalar>::Points f) {
  using Vec3 = typename Shapes<typename Law::Scalar>::Vec3;
  const Index n = in.x.cols();
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = in.x.col(i);
    Vec3 fi = Vec3::Zero();  // summed in registers, written once per row
    for (Index j = i + 1; j < n; ++j) {
      const Vec3 fij = law.force(in.x.col(j) - xi, in.mass[i], in.mass[j]);
      fi += fij;
      f.col(j) -= fij;
    }
    f.col(i) += fi;
  }
}

template <class Law>
typename Law::Scalar pair_potential(const Law& law, const BasicForceInput<typename Law::Scalar>& in) {
  const Index n = in.x.cols();
  typename Law::Scalar u = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) u += law.potential(in.x.col(j) - in.x.col(i), in.mass[i], in.mass[j]);
  }
  return u;
}

// With K = d force_i / d d: d f_i / d x_j = K, d f_i / d x_i = -K, and f_j = -f_i.
template <class Law>
void add_pair_jacobian(const Law& law, const BasicForceInput<typename Law::Scalar>& in,
                       BasicJacobianSink<typename Law::Scalar>& sink) {
  const Index n = in.x.cols();
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) {
      const typename Shapes<typename Law::Scalar>::Mat3 K =
          law.stiffness(in.x.col(j) - in.x.col(i), in.mass[i], in.mass[j]);
      sink.add_pair_blocks(i, j, K, nullptr);
    }
  }
}

}  // namespace odeval

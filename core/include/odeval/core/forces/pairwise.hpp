#pragma once
// Forces between every pair of particles. Each unordered pair {i, j} is
// evaluated once and applied to both bodies with opposite signs (Newton's
// third law): N (N - 1) / 2 evaluations of the pair law per force
// evaluation, and total momentum conserved to roundoff.
//
// A pair law is a small value type with, for d = x_j - x_i and the masses:
//   Vec3 force(const Vec3& d, Real mi, Real mj)      the force on i (on j: minus it)
//   Real potential(const Vec3& d, Real mi, Real mj)  the pair's potential energy
//   Mat3 stiffness(const Vec3& d, Real mi, Real mj)  d force / d d
// The loops here are the only ones a pairwise force runs, so a test that
// counts a law's calls counts the force's pair evaluations.

#include <odeval/core/force.hpp>

namespace odeval {

template <class Law>
void accumulate_pairs(const Law& law, const ForceInput& in, Points f) {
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
Real pair_potential(const Law& law, const ForceInput& in) {
  const Index n = in.x.cols();
  Real u = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) u += law.potential(in.x.col(j) - in.x.col(i), in.mass[i], in.mass[j]);
  }
  return u;
}

// With K = d force_i / d d: d f_i / d x_j = K, d f_i / d x_i = -K, and f_j = -f_i.
template <class Law>
void add_pair_jacobian(const Law& law, const ForceInput& in, JacobianSink& sink) {
  const Index n = in.x.cols();
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) {
      const Mat3 K = law.stiffness(in.x.col(j) - in.x.col(i), in.mass[i], in.mass[j]);
      sink.add_pair_blocks(i, j, K, nullptr);
    }
  }
}

}  // namespace odeval

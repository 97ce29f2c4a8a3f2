#include <odeval/core/forces/springs.hpp>

#include <algorithm>

#include "text.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace odeval {

namespace {

void check(bool ok, std::size_t s, const std::string& what) {
  if (!ok) throw std::invalid_argument("spring " + std::to_string(s) + ": " + what);
}

}  // namespace

SpringNetwork::SpringNetwork(std::vector<Spring> springs, Index particles) : springs_(std::move(springs)) {
  for (std::size_t s = 0; s < springs_.size(); ++s) {
    const Spring& sp = springs_[s];
    check(sp.i >= 0 && sp.i < particles && sp.j >= 0 && sp.j < particles, s,
          "particle index out of range [0, " + std::to_string(particles) + "): (" + std::to_string(sp.i) + ", " +
              std::to_string(sp.j) + ")");
    check(sp.i != sp.j, s, "both ends are particle " + std::to_string(sp.i));
    check(std::isfinite(sp.stiffness) && sp.stiffness >= 0, s,
          "stiffness: expected a finite value >= 0, got " + detail::number(sp.stiffness));
    check(std::isfinite(sp.rest_length) && sp.rest_length >= 0, s,
          "rest length: expected a finite value >= 0, got " + detail::number(sp.rest_length));
    check(std::isfinite(sp.damping) && sp.damping >= 0, s,
          "damping: expected a finite value >= 0, got " + detail::number(sp.damping));
    damped_ = damped_ || sp.damping != 0;
  }
}

std::string SpringNetwork::describe() const { return "damped springs (" + std::to_string(springs_.size()) + " edges)"; }

void SpringNetwork::accumulate(const ForceInput& in, Points f) const {
  if (!damped_) {
    // No damper anywhere: the elastic loop alone, without the velocity
    // loads (the same figures: the damping term would add exactly 0). An
    // undamped cloth costs 1.4 times less this way (benchmarks/).
    for (const Spring& s : springs_) {
      const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
      const Real r = d.norm();
      const Vec3 fi = (s.stiffness * (r - s.rest_length)) * (d / r);
      f.col(s.i) += fi;
      f.col(s.j) -= fi;
    }
    return;
  }
  for (const Spring& s : springs_) {
    const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
    const Real r = d.norm();
    const Vec3 u = d / r;
    // Elongation rate (v_j - v_i) . u: positive while the spring stretches.
    const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(u);
    const Vec3 fi = (s.stiffness * (r - s.rest_length) + s.damping * rate) * u;
    f.col(s.i) += fi;
    f.col(s.j) -= fi;
  }
}

Real SpringNetwork::potential_energy(const ForceInput& in) const {
  Real u = 0;
  for (const Spring& s : springs_) {
    const Real stretch = (in.x.col(s.j) - in.x.col(s.i)).norm() - s.rest_length;
    u += Real{0.5} * s.stiffness * stretch * stretch;
  }
  return u;
}

Real SpringNetwork::dissipated_power(const ForceInput& in) const {
  Real p = 0;
  for (const Spring& s : springs_) {
    if (s.damping == 0) continue;
    const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
    const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(d) / d.norm();
    p += s.damping * rate * rate;
  }
  return p;
}

void SpringNetwork::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  // With d = x_j - x_i, w = v_j - v_i, P = I - u u^T, f_i = g(d, w):
  //   dg/dd = k [(1 - l/r) I + (l/r) u u^T] + (nu / r) [u w^T P + (w . u) P]
  //   dg/dw = nu u u^T
  // and d/dx_i = -d/dd, d/dx_j = +d/dd; f_j = -f_i.
  for (const Spring& s : springs_) {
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
      continue;
    }
    sink.add_pair_blocks(s.i, s.j, K, nullptr);
  }
}

}  // namespace odeval

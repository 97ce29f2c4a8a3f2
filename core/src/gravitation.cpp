#include <odeval/core/forces/gravitation.hpp>

#include "text.hpp"

#include <cmath>
#include <stdexcept>

namespace odeval {

Gravitation::Gravitation(Real G, Real softening) : G_(G), eps_(softening) {
  if (!std::isfinite(G) || G <= 0) {
    throw std::invalid_argument("gravitation G: expected a finite value > 0, got " + detail::number(G));
  }
  if (!std::isfinite(softening) || softening < 0) {
    throw std::invalid_argument("gravitation softening: expected a finite value >= 0, got " +
                                detail::number(softening));
  }
}

std::string Gravitation::describe() const {
  return "gravitation G = " + detail::number(G_) + ", softening = " + detail::number(eps_);
}

void Gravitation::accumulate(const ForceInput& in, Points f) const {
  const Index n = in.x.cols();
  const Real eps2 = eps_ * eps_;
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = in.x.col(i);
    const Real gmi = G_ * in.mass[i];
    Vec3 fi = Vec3::Zero();
    for (Index j = i + 1; j < n; ++j) {
      const Vec3 d = in.x.col(j) - xi;
      const Real s = d.squaredNorm() + eps2;
      const Vec3 fij = (gmi * in.mass[j] / (s * std::sqrt(s))) * d;
      fi += fij;
      f.col(j) -= fij;
    }
    f.col(i) += fi;
  }
}

Real Gravitation::potential_energy(const ForceInput& in) const {
  const Index n = in.x.cols();
  const Real eps2 = eps_ * eps_;
  Real u = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) {
      u -= G_ * in.mass[i] * in.mass[j] / std::sqrt((in.x.col(j) - in.x.col(i)).squaredNorm() + eps2);
    }
  }
  return u;
}

void Gravitation::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  // d f_i / d d = G m_i m_j (I s^{-3/2} - 3 d d^T s^{-5/2}),  d = x_j - x_i.
  const Index n = in.x.cols();
  const Real eps2 = eps_ * eps_;
  for (Index i = 0; i < n; ++i) {
    for (Index j = i + 1; j < n; ++j) {
      const Vec3 d = in.x.col(j) - in.x.col(i);
      const Real s = d.squaredNorm() + eps2;
      const Real s32 = s * std::sqrt(s);
      const Mat3 K = (G_ * in.mass[i] * in.mass[j] / s32) * (Mat3::Identity() - (3 / s) * d * d.transpose());
      sink.add_position_block(i, j, K);
      sink.add_position_block(i, i, -K);
      sink.add_position_block(j, i, K);
      sink.add_position_block(j, j, -K);
    }
  }
}

}  // namespace odeval

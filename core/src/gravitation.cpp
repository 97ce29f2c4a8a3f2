#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/pairwise.hpp>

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

namespace {

// Newton's law of gravitation for one pair, Plummer-softened.
struct NewtonianPair {
  Real G;
  Real eps2;
  [[nodiscard]] Vec3 force(const Vec3& d, Real mi, Real mj) const {
    const Real s = d.squaredNorm() + eps2;
    return (G * mi * mj / (s * std::sqrt(s))) * d;
  }
  [[nodiscard]] Real potential(const Vec3& d, Real mi, Real mj) const {
    return -G * mi * mj / std::sqrt(d.squaredNorm() + eps2);
  }
  // d force / d d = G m_i m_j (I s^{-3/2} - 3 d d^T s^{-5/2}).
  [[nodiscard]] Mat3 stiffness(const Vec3& d, Real mi, Real mj) const {
    const Real s = d.squaredNorm() + eps2;
    return (G * mi * mj / (s * std::sqrt(s))) * (Mat3::Identity() - (3 / s) * d * d.transpose());
  }
};

}  // namespace

void Gravitation::accumulate(const ForceInput& in, Points f) const {
  accumulate_pairs(NewtonianPair{G_, eps_ * eps_}, in, f);
}

Real Gravitation::potential_energy(const ForceInput& in) const {
  return pair_potential(NewtonianPair{G_, eps_ * eps_}, in);
}

void Gravitation::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  add_pair_jacobian(NewtonianPair{G_, eps_ * eps_}, in, sink);
}

}  // namespace odeval

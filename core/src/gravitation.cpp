#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/pairwise.hpp>

#include <odeval/core/number_text.hpp>

#include <cmath>
#include <stdexcept>

namespace odeval {

template <class S>
BasicGravitation<S>::BasicGravitation(S G, S softening) : G_(G), eps_(softening) {
  if (!std::isfinite(G) || G <= 0) {
    throw std::invalid_argument("gravitation G: expected a finite value > 0, got " + number_text(G, 17));
  }
  if (!std::isfinite(softening) || softening < 0) {
    throw std::invalid_argument("gravitation softening: expected a finite value >= 0, got " +
                                number_text(softening, 17));
  }
}

template <class S>
std::string BasicGravitation<S>::describe() const {
  return "gravitation G = " + number_text(G_, 17) + ", softening = " + number_text(eps_, 17);
}

namespace {

// Newton's law of gravitation for one pair, Plummer-softened.
template <class S>
struct NewtonianPair {
  using Scalar = S;
  using Vec3 = typename Shapes<S>::Vec3;
  using Mat3 = typename Shapes<S>::Mat3;
  S G;
  S eps2;
  [[nodiscard]] Vec3 force(const Vec3& d, S mi, S mj) const {
    const S s = d.squaredNorm() + eps2;
    return (G * mi * mj / (s * std::sqrt(s))) * d;
  }
  [[nodiscard]] S potential(const Vec3& d, S mi, S mj) const {
    return -G * mi * mj / std::sqrt(d.squaredNorm() + eps2);
  }
  // d force / d d = G m_i m_j (I s^{-3/2} - 3 d d^T s^{-5/2}).
  [[nodiscard]] Mat3 stiffness(const Vec3& d, S mi, S mj) const {
    const S s = d.squaredNorm() + eps2;
    return (G * mi * mj / (s * std::sqrt(s))) * (Mat3::Identity() - (3 / s) * d * d.transpose());
  }
};

}  // namespace

template <class S>
void BasicGravitation<S>::accumulate(const ForceInput& in, Points f) const {
  accumulate_pairs(NewtonianPair<S>{G_, eps_ * eps_}, in, f);
}

template <class S>
S BasicGravitation<S>::potential_energy(const ForceInput& in) const {
  return pair_potential(NewtonianPair<S>{G_, eps_ * eps_}, in);
}

template <class S>
void BasicGravitation<S>::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  add_pair_jacobian(NewtonianPair<S>{G_, eps_ * eps_}, in, sink);
}

template class BasicGravitation<float>;
template class BasicGravitation<double>;
template class BasicGravitation<long double>;

}  // namespace odeval

#include <odeval/core/forces/springs.hpp>

#include <odeval/core/number_text.hpp>
#include "spring_terms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace odeval {

namespace {

void check(bool ok, std::size_t s, const std::string& what) {
  if (!ok) throw std::invalid_argument("spring " + std::to_string(s) + ": " + what);
}

// The edge loop on plain pointers, for any outer strides (columns of x, v
// and f at x + xs i, ...); Contiguous fixes them at 3, the layout of every
// State and Matrix3X, so that the index arithmetic folds. Through Eigen's
// Ref (a column addressed by its run-time outer stride) the loop took 5-8%
// longer than the benchmarks' hand-written one; this one takes the same
// time. The arithmetic is detail::spring_force's, term by term in Eigen's
// order, so the forces are the same bits (tested). Undamped, the elastic
// term alone without the velocity loads (the same figures: the damping term
// would add exactly 0); an undamped cloth costs 1.4 times less this way.
template <bool Damped, bool Contiguous, class S>
void add_spring_forces(const std::vector<BasicSpring<S>>& springs, const S* __restrict x, Index xs,
                       const S* __restrict v, Index vs, S* __restrict f, Index fs) {
  if constexpr (Contiguous) xs = vs = fs = 3;
  for (const BasicSpring<S>& s : springs) {
    const S* xi = x + xs * s.i;
    const S* xj = x + xs * s.j;
    const S d0 = xj[0] - xi[0];
    const S d1 = xj[1] - xi[1];
    const S d2 = xj[2] - xi[2];
    const S r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    S g0, g1, g2;
    if constexpr (Damped) {
      const S u0 = d0 / r, u1 = d1 / r, u2 = d2 / r;
      const S* vi = v + vs * s.i;
      const S* vj = v + vs * s.j;
      const S rate = (vj[0] - vi[0]) * u0 + (vj[1] - vi[1]) * u1 + (vj[2] - vi[2]) * u2;
      const S magnitude = s.stiffness * (r - s.rest_length) + s.damping * rate;
      g0 = magnitude * u0, g1 = magnitude * u1, g2 = magnitude * u2;
    } else {
      const S magnitude = s.stiffness * (r - s.rest_length);
      g0 = magnitude * (d0 / r), g1 = magnitude * (d1 / r), g2 = magnitude * (d2 / r);
    }
    S* fi = f + fs * s.i;
    S* fj = f + fs * s.j;
    fi[0] += g0;
    fi[1] += g1;
    fi[2] += g2;
    fj[0] -= g0;
    fj[1] -= g1;
    fj[2] -= g2;
  }
}

template <bool Damped, class S>
void add_spring_forces(const std::vector<BasicSpring<S>>& springs, const BasicForceInput<S>& in,
                       typename Shapes<S>::Points f) {
  const Index xs = in.x.outerStride(), vs = in.v.outerStride(), fs = f.outerStride();
  if (xs == 3 && vs == 3 && fs == 3) {
    add_spring_forces<Damped, true, S>(springs, in.x.data(), xs, in.v.data(), vs, f.data(), fs);
  } else {
    add_spring_forces<Damped, false, S>(springs, in.x.data(), xs, in.v.data(), vs, f.data(), fs);
  }
}

}  // namespace

template <class S>
BasicSpringNetwork<S>::BasicSpringNetwork(std::vector<Spring> springs, Index particles) : springs_(std::move(springs)) {
  for (std::size_t s = 0; s < springs_.size(); ++s) {
    const Spring& sp = springs_[s];
    check(sp.i >= 0 && sp.i < particles && sp.j >= 0 && sp.j < particles, s,
          "particle index out of range [0, " + std::to_string(particles) + "): (" + std::to_string(sp.i) + ", " +
              std::to_string(sp.j) + ")");
    check(sp.i != sp.j, s, "both ends are particle " + std::to_string(sp.i));
    check(std::isfinite(sp.stiffness) && sp.stiffness >= 0, s,
          "stiffness: expected a finite value >= 0, got " + number_text(sp.stiffness, 17));
    check(std::isfinite(sp.rest_length) && sp.rest_length >= 0, s,
          "rest length: expected a finite value >= 0, got " + number_text(sp.rest_length, 17));
    check(std::isfinite(sp.damping) && sp.damping >= 0, s,
          "damping: expected a finite value >= 0, got " + number_text(sp.damping, 17));
    damped_ = damped_ || sp.damping != 0;
  }
}

template <class S>
std::string BasicSpringNetwork<S>::describe() const {
  return "damped springs (" + std::to_string(springs_.size()) + " edges)";
}

template <class S>
void BasicSpringNetwork<S>::accumulate(const ForceInput& in, Points f) const {
  if (damped_) {
    add_spring_forces<true, S>(springs_, in, f);
  } else {
    add_spring_forces<false, S>(springs_, in, f);
  }
}

template <class S>
S BasicSpringNetwork<S>::potential_energy(const ForceInput& in) const {
  S u = 0;
  for (const Spring& s : springs_) u += detail::spring_potential(s, in);
  return u;
}

template <class S>
S BasicSpringNetwork<S>::dissipated_power(const ForceInput& in) const {
  S p = 0;
  for (const Spring& s : springs_) p += detail::spring_power(s, in);
  return p;
}

template <class S>
void BasicSpringNetwork<S>::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  for (const Spring& s : springs_) detail::add_spring_jacobian(s, in, sink);
}

template class BasicSpringNetwork<float>;
template class BasicSpringNetwork<double>;
template class BasicSpringNetwork<long double>;

}  // namespace odeval

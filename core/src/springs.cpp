#include <odeval/core/forces/springs.hpp>

#include "spring_terms.hpp"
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
    const Vec3 fi = detail::spring_force(s, in);
    f.col(s.i) += fi;
    f.col(s.j) -= fi;
  }
}

Real SpringNetwork::potential_energy(const ForceInput& in) const {
  Real u = 0;
  for (const Spring& s : springs_) u += detail::spring_potential(s, in);
  return u;
}

Real SpringNetwork::dissipated_power(const ForceInput& in) const {
  Real p = 0;
  for (const Spring& s : springs_) p += detail::spring_power(s, in);
  return p;
}

void SpringNetwork::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  for (const Spring& s : springs_) detail::add_spring_jacobian(s, in, sink);
}

}  // namespace odeval

#include <odeval/core/particle_system.hpp>

#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace odeval {

namespace {
std::vector<bool> none_pinned(Index n) { return std::vector<bool>(static_cast<std::size_t>(n), false); }

// Adds each force's term to f, in order.
void add_forces(std::span<const std::shared_ptr<const Force>> forces, const ForceInput& in, Points f) {
  for (const auto& force : forces) force->accumulate(in, f);
}
}  // namespace

ParticleSystem::ParticleSystem(VectorX masses) : ParticleSystem(masses, none_pinned(masses.size())) {}

ParticleSystem::ParticleSystem(VectorX masses, std::vector<bool> pinned)
    : mass_(std::move(masses)), inverse_mass_(mass_.size()) {
  if (static_cast<Index>(pinned.size()) != mass_.size()) {
    throw std::invalid_argument("pinned flags: expected one per particle (" + std::to_string(mass_.size()) + "), got " +
                                std::to_string(pinned.size()));
  }
  for (Index i = 0; i < mass_.size(); ++i) {
    if (!std::isfinite(mass_[i]) || mass_[i] <= 0) {
      throw std::invalid_argument("mass of particle " + std::to_string(i) + ": expected a finite value > 0, got " +
                                  detail::number(mass_[i]));
    }
    inverse_mass_[i] = pinned[static_cast<std::size_t>(i)] ? Real{0} : 1 / mass_[i];
  }
}

Index ParticleSystem::pinned_count() const { return (inverse_mass_.array() == 0).count(); }

void ParticleSystem::add(std::shared_ptr<const Force> force) {
  if (!force) throw std::invalid_argument("ParticleSystem::add: null force");
  forces_.push_back(std::move(force));
}

bool ParticleSystem::velocity_dependent() const {
  for (const auto& f : forces_) {
    if (f->velocity_dependent()) return true;
  }
  return false;
}

void ParticleSystem::total_force(Real t, ConstPoints x, ConstPoints v, Points f) const {
  f.setZero();
  add_forces(forces_, {t, x, v, mass_}, f);
}

void ParticleSystem::accelerations(Real t, ConstPoints x, ConstPoints v, Points a) const {
  // Contiguous (every State): one fill; Eigen's setZero on a strided view
  // walks it column by column (2% of an undamped cloth's evaluation).
  if (a.outerStride() == 3) {
    std::fill(a.data(), a.data() + 3 * a.cols(), Real{0});
  } else {
    a.setZero();
  }
  if (forces_.empty()) return;
  const ForceInput in{t, x, v, mass_};
  add_forces(std::span(forces_).first(forces_.size() - 1), in, a);
  // The last force scales by 1 / m in its own pass over a where it can.
  forces_.back()->accumulate_then_scale(in, a, inverse_mass_);
}

void ParticleSystem::derivative(Real t, const State& s, State& dsdt) const {
  dsdt.resize(s.size());
  dsdt.x() = s.v();
  accelerations(t, s.x(), s.v(), dsdt.v());
}

void ParticleSystem::add_jacobian(Real t, const State& s, JacobianSink& sink) const {
  const ForceInput in{t, s.x(), s.v(), mass_};
  for (const auto& force : forces_) force->add_jacobian(in, sink);
}

Real ParticleSystem::kinetic_energy(const State& s) const {
  // Pinned particles have zero velocity; their (finite) mass adds nothing.
  return Real{0.5} * (s.v().colwise().squaredNorm().transpose().cwiseProduct(mass_)).sum();
}

Real ParticleSystem::potential_energy(const State& s, Real t) const {
  const ForceInput in{t, s.x(), s.v(), mass_};
  Real e = 0;
  for (const auto& force : forces_) e += force->potential_energy(in);
  return e;
}

Real ParticleSystem::energy(const State& s, Real t) const { return kinetic_energy(s) + potential_energy(s, t); }

Real ParticleSystem::dissipated_power(const State& s, Real t) const {
  const ForceInput in{t, s.x(), s.v(), mass_};
  Real p = 0;
  for (const auto& force : forces_) p += force->dissipated_power(in);
  return p;
}

Vec3 ParticleSystem::momentum(const State& s) const { return s.v() * mass_; }

Vec3 ParticleSystem::angular_momentum(const State& s) const {
  Vec3 l = Vec3::Zero();
  for (Index i = 0; i < size(); ++i) l += mass_[i] * s.x().col(i).cross(s.v().col(i));
  return l;
}

void ParticleSystem::hold_pinned(State& s) const {
  for (Index i = 0; i < size(); ++i) {
    if (pinned(i)) s.v().col(i).setZero();
  }
}

}  // namespace odeval

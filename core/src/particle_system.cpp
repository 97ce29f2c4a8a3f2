#include <odeval/core/particle_system.hpp>

#include <odeval/core/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace odeval {

namespace {
std::vector<bool> none_pinned(Index n) { return std::vector<bool>(static_cast<std::size_t>(n), false); }

// Adds each force's term to f, in order.
template <class S>
void add_forces(std::span<const std::shared_ptr<const BasicForce<S>>> forces, const BasicForceInput<S>& in,
                typename Shapes<S>::Points f) {
  for (const auto& force : forces) force->accumulate(in, f);
}
}  // namespace

template <class S>
BasicParticleSystem<S>::BasicParticleSystem(VectorX masses) : BasicParticleSystem(masses, none_pinned(masses.size())) {}

template <class S>
BasicParticleSystem<S>::BasicParticleSystem(VectorX masses, std::vector<bool> pinned)
    : mass_(std::move(masses)), inverse_mass_(mass_.size()) {
  if (static_cast<Index>(pinned.size()) != mass_.size()) {
    throw std::invalid_argument("pinned flags: expected one per particle (" + std::to_string(mass_.size()) + "), got " +
                                std::to_string(pinned.size()));
  }
  for (Index i = 0; i < mass_.size(); ++i) {
    if (!std::isfinite(mass_[i]) || mass_[i] <= 0) {
      throw std::invalid_argument("mass of particle " + std::to_string(i) + ": expected a finite value > 0, got " +
                                  number_text(mass_[i], 17));
    }
    inverse_mass_[i] = pinned[static_cast<std::size_t>(i)] ? S{0} : 1 / mass_[i];
  }
}

template <class S>
Index BasicParticleSystem<S>::pinned_count() const {
  return (inverse_mass_.array() == 0).count();
}

template <class S>
void BasicParticleSystem<S>::add(std::shared_ptr<const Force> force) {
  if (!force) throw std::invalid_argument("ParticleSystem::add: null force");
  forces_.push_back(std::move(force));
}

template <class S>
bool BasicParticleSystem<S>::velocity_dependent() const {
  for (const auto& f : forces_) {
    if (f->velocity_dependent()) return true;
  }
  return false;
}

template <class S>
bool BasicParticleSystem<S>::time_dependent() const {
  for (const auto& f : forces_) {
    if (f->time_dependent()) return true;
  }
  return false;
}

template <class S>
void BasicParticleSystem<S>::total_force(S t, ConstPoints x, ConstPoints v, Points f) const {
  f.setZero();
  add_forces<S>(forces_, {t, x, v, mass_}, f);
}

template <class S>
void BasicParticleSystem<S>::accelerations(S t, ConstPoints x, ConstPoints v, Points a) const {
  // Contiguous (every State): one fill; Eigen's setZero on a strided view
  // walks it column by column (2% of an undamped cloth's evaluation).
  if (a.outerStride() == 3) {
    std::fill(a.data(), a.data() + 3 * a.cols(), S{0});
  } else {
    a.setZero();
  }
  if (forces_.empty()) return;
  const BasicForceInput<S> in{t, x, v, mass_};
  add_forces<S>(std::span(forces_).first(forces_.size() - 1), in, a);
  // The last force scales by 1 / m in its own pass over a where it can.
  forces_.back()->accumulate_then_scale(in, a, inverse_mass_);
}

template <class S>
void BasicParticleSystem<S>::derivative(S t, const State& s, State& dsdt) const {
  dsdt.resize(s.size());
  dsdt.x() = s.v();
  accelerations(t, s.x(), s.v(), dsdt.v());
}

template <class S>
void BasicParticleSystem<S>::add_jacobian(S t, const State& s, JacobianSink& sink) const {
  const BasicForceInput<S> in{t, s.x(), s.v(), mass_};
  for (const auto& force : forces_) force->add_jacobian(in, sink);
}

template <class S>
S BasicParticleSystem<S>::kinetic_energy(const State& s) const {
  // Pinned particles have zero velocity; their (finite) mass adds nothing.
  return S{0.5} * (s.v().colwise().squaredNorm().transpose().cwiseProduct(mass_)).sum();
}

template <class S>
S BasicParticleSystem<S>::potential_energy(const State& s, S t) const {
  const BasicForceInput<S> in{t, s.x(), s.v(), mass_};
  S e = 0;
  for (const auto& force : forces_) e += force->potential_energy(in);
  return e;
}

template <class S>
S BasicParticleSystem<S>::energy(const State& s, S t) const {
  return kinetic_energy(s) + potential_energy(s, t);
}

template <class S>
S BasicParticleSystem<S>::dissipated_power(const State& s, S t) const {
  const BasicForceInput<S> in{t, s.x(), s.v(), mass_};
  S p = 0;
  for (const auto& force : forces_) p += force->dissipated_power(in);
  return p;
}

template <class S>
typename BasicParticleSystem<S>::Vec3 BasicParticleSystem<S>::momentum(const State& s) const {
  return s.v() * mass_;
}

template <class S>
typename BasicParticleSystem<S>::Vec3 BasicParticleSystem<S>::angular_momentum(const State& s) const {
  Vec3 l = Vec3::Zero();
  for (Index i = 0; i < size(); ++i) l += mass_[i] * s.x().col(i).cross(s.v().col(i));
  return l;
}

template <class S>
void BasicParticleSystem<S>::hold_pinned(State& s) const {
  for (Index i = 0; i < size(); ++i) {
    if (pinned(i)) s.v().col(i).setZero();
  }
}

template class BasicParticleSystem<float>;
template class BasicParticleSystem<double>;
template class BasicParticleSystem<long double>;

}  // namespace odeval

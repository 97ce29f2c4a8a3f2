#pragma once
// N particles (masses, pinned flags) and the forces acting on them, in
// scalar S (compiled for float, double and long double).
//
// A pinned particle has infinite inertia: its inverse mass is 0, so every
// integrator leaves it exactly where it is (its velocity is held at zero).
// Its mass still enters gravitation.

#include <odeval/core/force.hpp>
#include <odeval/core/state.hpp>

#include <memory>
#include <vector>

namespace odeval {

template <class S>
class BasicParticleSystem {
 public:
  using Scalar = S;
  using Force = BasicForce<S>;
  using State = BasicState<S>;
  using JacobianSink = BasicJacobianSink<S>;
  using Vec3 = typename Shapes<S>::Vec3;
  using VectorX = typename Shapes<S>::VectorX;
  using Points = typename Shapes<S>::Points;
  using ConstPoints = typename Shapes<S>::ConstPoints;

  BasicParticleSystem() = default;
  // Throws std::invalid_argument on a non-positive or non-finite mass, or when
  // `pinned` does not have one entry per particle.
  BasicParticleSystem(VectorX masses, std::vector<bool> pinned);
  explicit BasicParticleSystem(VectorX masses);

  [[nodiscard]] Index size() const { return mass_.size(); }
  [[nodiscard]] const VectorX& masses() const { return mass_; }
  [[nodiscard]] const VectorX& inverse_masses() const { return inverse_mass_; }
  [[nodiscard]] bool pinned(Index i) const { return inverse_mass_[i] == 0; }
  [[nodiscard]] Index pinned_count() const;

  void add(std::shared_ptr<const Force> force);
  [[nodiscard]] const std::vector<std::shared_ptr<const Force>>& forces() const { return forces_; }
  [[nodiscard]] bool velocity_dependent() const;
  // True when any force depends on t explicitly (a driving force).
  [[nodiscard]] bool time_dependent() const;

  // f = sum of all forces (overwrites f).
  void total_force(S t, ConstPoints x, ConstPoints v, Points f) const;
  // a = f / m, zero on pinned particles (overwrites a).
  void accelerations(S t, ConstPoints x, ConstPoints v, Points a) const;
  // The first-order right-hand side dX/dt = (v, a) on the 6N layout of State.
  void derivative(S t, const State& s, State& dsdt) const;
  void add_jacobian(S t, const State& s, JacobianSink& sink) const;

  [[nodiscard]] S kinetic_energy(const State& s) const;
  [[nodiscard]] S potential_energy(const State& s, S t = 0) const;
  [[nodiscard]] S energy(const State& s, S t = 0) const;
  [[nodiscard]] S dissipated_power(const State& s, S t = 0) const;
  [[nodiscard]] Vec3 momentum(const State& s) const;
  // About the origin.
  [[nodiscard]] Vec3 angular_momentum(const State& s) const;

  // Sets the velocity of every pinned particle to zero.
  void hold_pinned(State& s) const;

 private:
  VectorX mass_;
  VectorX inverse_mass_;
  std::vector<std::shared_ptr<const Force>> forces_;
};

extern template class BasicParticleSystem<float>;
extern template class BasicParticleSystem<double>;
extern template class BasicParticleSystem<long double>;

using ParticleSystem = BasicParticleSystem<Real>;

}  // namespace odeval

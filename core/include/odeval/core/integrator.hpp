#pragma once
// The fixed-step integrator interface.
//
// An Integrator object advances one trajectory: it owns the scratch buffers
// of its stages (allocated on the first step, reused afterwards, so a step
// never touches the heap) and may carry the last force evaluation from one
// step to the next. Call reset() before stepping a state that the previous
// step() did not produce.

#include <odeval/core/particle_system.hpp>

#include <cstdint>
#include <string_view>

namespace odeval {

struct IntegratorTraits {
  std::string_view name;
  // Order of the global error for position-only forces, and with
  // velocity-dependent forces (damping, drag) as the scheme is implemented.
  int order;
  int order_velocity_dependent;
  bool symplectic;  // for position-only forces
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  [[nodiscard]] virtual IntegratorTraits traits() const = 0;

  // Advances s from time t to t + h.
  virtual void step(const ParticleSystem& system, State& s, Real t, Real h) = 0;

  // Forgets anything carried over from the previous step.
  virtual void reset() {}

  // Evaluations of the total force since construction.
  [[nodiscard]] std::uint64_t force_evaluations() const { return evaluations_; }

  // Expected order of this scheme on `system`.
  [[nodiscard]] int order_on(const ParticleSystem& system) const {
    const IntegratorTraits t = traits();
    return system.velocity_dependent() ? t.order_velocity_dependent : t.order;
  }

 protected:
  void accelerations(const ParticleSystem& system, Real t, ConstPoints x, ConstPoints v, Points a) {
    ++evaluations_;
    system.accelerations(t, x, v, a);
  }

 private:
  std::uint64_t evaluations_ = 0;
};

}  // namespace odeval

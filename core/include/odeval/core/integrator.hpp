#pragma once
// The fixed-step integrator interface.
//
// An Integrator object advances one trajectory: it owns the scratch buffers
// of its stages (allocated on the first step, reused afterwards, so a step
// never touches the heap) and may carry the last force evaluation (the
// Verlet methods) or its Newton matrix (the implicit methods) from one step
// to the next. Call reset() before stepping a state that the previous
// step() did not produce.

#include <odeval/core/particle_system.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace odeval {

// A step that could not be taken (an implicit method's Newton iteration did
// not converge, or its matrix was singular). The driver reports it with its
// time; it is a result of the run, like a divergence, not a crash.
class StepFailure : public std::runtime_error {
 public:
  StepFailure(const std::string& what, Real time) : std::runtime_error(what), time_(time) {}
  [[nodiscard]] Real time() const { return time_; }

 private:
  Real time_;
};

// What an implicit method does beside evaluating forces, since its
// construction: its linear algebra, counted, with the typical time of one
// operation of each kind and of one force evaluation for scale (all zero for
// the explicit methods). A Jacobian evaluation, a factorisation or a solve
// costs its seconds / force_evaluation_seconds force evaluations, on this
// problem and in this run. The times are medians over a sample of the calls
// (sampled_timer.hpp): robust to a thread descheduled mid-call.
struct LinearAlgebraWork {
  std::uint64_t jacobian_evaluations = 0;  // force Jacobians, each assembled into a step matrix
  std::uint64_t factorisations = 0;        // LU or LDL^T factorisations of a step matrix
  std::uint64_t solves = 0;                // linear solves (by a factorisation or by BiCGSTAB)
  double force_evaluation_seconds = 0;     // one force evaluation
  double jacobian_seconds = 0;             // evaluating and assembling one Jacobian
  double factorisation_seconds = 0;        // one factorisation
  double solve_seconds = 0;                // one solve
};

struct IntegratorTraits {
  // The catalog's name; a method with parameters writes them after it
  // (integrator_catalog.hpp), and that text lives as long as the integrator.
  std::string_view name;
  // Order of the global error for position-only forces, and with
  // velocity-dependent forces (damping, drag) as the scheme is implemented.
  int order;
  int order_velocity_dependent;
  bool symplectic;  // for position-only forces
  // The step moves the particles by projecting the springs' constraints
  // (XPBD) rather than through the springs' force: a study that replaces
  // the forces by their linearisation would leave it only its prediction.
  bool projects_springs = false;
};

// One parameter of a method that takes some, written "name:key=value,..."
// (integrator_catalog.hpp): an integer >= 1.
struct IntegratorParameter {
  std::string_view key;
  int default_value;
  std::string_view meaning;
};

// An integrator in scalar S: it steps a BasicState<S> of a
// BasicParticleSystem<S>. The explicit methods exist for float, double and
// long double (integrator_catalog.hpp); the implicit ones in double only.
template <class S>
class BasicIntegrator {
 public:
  using Scalar = S;
  using ParticleSystem = BasicParticleSystem<S>;
  using State = BasicState<S>;
  using Points = typename Shapes<S>::Points;
  using ConstPoints = typename Shapes<S>::ConstPoints;

  virtual ~BasicIntegrator() = default;

  [[nodiscard]] virtual IntegratorTraits traits() const = 0;

  // Advances s from time t to t + h.
  virtual void step(const ParticleSystem& system, State& s, S t, S h) = 0;

  // Forgets anything carried over from the previous step.
  virtual void reset() {}

  // Evaluations of the total force since construction.
  [[nodiscard]] std::uint64_t force_evaluations() const { return evaluations_; }
  // Evaluations of the force Jacobian (implicit methods) since construction.
  [[nodiscard]] std::uint64_t jacobian_evaluations() const { return jacobian_evaluations_; }

  // Its linear algebra since construction (implicit methods; see
  // LinearAlgebraWork). The default: the Jacobian count only, untimed.
  [[nodiscard]] virtual LinearAlgebraWork linear_algebra() const {
    LinearAlgebraWork w;
    w.jacobian_evaluations = jacobian_evaluations_;
    return w;
  }

  // Expected order of this scheme on `system`.
  [[nodiscard]] int order_on(const ParticleSystem& system) const {
    const IntegratorTraits t = traits();
    return system.velocity_dependent() ? t.order_velocity_dependent : t.order;
  }

 protected:
  void accelerations(const ParticleSystem& system, S t, ConstPoints x, ConstPoints v, Points a) {
    ++evaluations_;
    system.accelerations(t, x, v, a);
  }
  void count_jacobian() { ++jacobian_evaluations_; }
  // For a method that evaluates the forces without accelerations(): counts
  // `n` evaluations (what it costs, in force evaluations).
  void count_force_evaluations(std::uint64_t n) { evaluations_ += n; }

 private:
  std::uint64_t evaluations_ = 0;
  std::uint64_t jacobian_evaluations_ = 0;
};

using Integrator = BasicIntegrator<Real>;

}  // namespace odeval

#pragma once
// Deliberately wrong integrators for the gates' mutation tests. Each is a copy
// of the built-in scheme it mutates with one plausible slip, and reports the
// built-in's traits: the tests swap it in under the built-in's name, so the
// gates judge it against what the real scheme promises.

#include <odeval/core/integrator.hpp>

namespace odeval::mutants {

// Symplectic Euler that drifts with the velocity it started the step with:
//   v' = v + h a(t, x, v),  x' = x + h v.
// The two updates no longer see each other: this is explicit Euler, whose
// energy on the oscillator grows by (1 + h^2 w^2) per step.
class SymplecticEulerOldVelocity final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"symplectic-euler", 1, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    a_.resize(3, s.size());
    accelerations(system, t, s.x(), s.v(), a_);
    s.x() += h * s.v();
    s.v() += h * a_;
  }

 private:
  Matrix3X a_;
};

// Velocity Verlet whose step ends after the drift: the end-of-step
// acceleration is still evaluated (and reused as the next first kick), but
// each step gives the velocity only h/2 of the force. The scheme is
// consistent with x'' = a / 2, not with the problem: it converges to the
// wrong motion, so no order can be fitted.
class VelocityVerletWithoutSecondKick final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"velocity-verlet", 2, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    if (a_.cols() != s.size()) {
      a_.resize(3, s.size());
      valid_ = false;
    }
    if (!valid_) accelerations(system, t, s.x(), s.v(), a_);
    s.v() += (h / 2) * a_;
    s.x() += h * s.v();
    accelerations(system, t + h, s.x(), s.v(), a_);
    valid_ = !system.velocity_dependent();
  }

  void reset() override { valid_ = false; }

 private:
  Matrix3X a_;
  bool valid_ = false;
};

// Classical RK4 with the weights b = (1/6, 1/2, 1/6, 1/6) instead of
// (1/6, 1/3, 1/3, 1/6). They still sum to 1 and satisfy sum b c = 1/2 and
// sum b c^2 = 1/3, but sum b_i a_ij c_j = 1/8, not 1/6: the scheme is
// exactly second order, which neither a consistency check nor a smoke run
// notices.
class RungeKutta4WrongWeights final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"rk4", 4, 4, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    const Index n = s.size();
    stage_.resize(n);
    sum_.resize(n);
    a_.resize(3, n);
    auto x = s.x();
    auto v = s.v();
    auto xs = stage_.x();
    auto vs = stage_.v();
    auto sx = sum_.x();  // k1 + 3 k2 + k3 + k4, position part
    auto sv = sum_.v();  // the same, velocity part

    accelerations(system, t, x, v, a_);  // k1
    sx = v;
    sv = a_;
    xs = x + (h / 2) * v;
    vs = v + (h / 2) * a_;
    accelerations(system, t + h / 2, xs, vs, a_);  // k2
    sx += 3 * vs;
    sv += 3 * a_;
    xs = x + (h / 2) * vs;
    vs = v + (h / 2) * a_;
    accelerations(system, t + h / 2, xs, vs, a_);  // k3
    sx += vs;
    sv += a_;
    xs = x + h * vs;
    vs = v + h * a_;
    accelerations(system, t + h, xs, vs, a_);  // k4
    sx += vs;
    sv += a_;
    x += (h / 6) * sx;
    v += (h / 6) * sv;
  }

 private:
  State stage_;
  State sum_;
  Matrix3X a_;
};

}  // namespace odeval::mutants

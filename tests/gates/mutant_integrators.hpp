#pragma once
// Deliberately wrong integrators for the gates' mutation tests. Each is a copy
// of the built-in scheme it mutates with one plausible slip, and reports the
// built-in's traits: the tests swap it in under the built-in's name, so the
// gates judge it against what the real scheme promises.

#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrator.hpp>
#include <odeval/core/integrators/verlet_kernel.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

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

// Explicit Euler that moves with the velocity it has just computed:
//   v' = v + h a(t, x, v),  x' = x + h v'.
// The commonest slip of the course's loop: it is symplectic Euler, whose
// energy stays bounded where explicit Euler's grows by 1 + (h w)^2 a step,
// and which lands below the exact free fall instead of above it.
class ExplicitEulerNewVelocity final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"explicit-euler", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    a_.resize(3, s.size());
    accelerations(system, t, s.x(), s.v(), a_);
    s.v() += h * a_;
    s.x() += h * s.v();
  }

 private:
  Matrix3X a_;
};

// Velocity Verlet with one of its kicks a full h instead of h/2: the
// velocity receives 3/2 of the force each step, the scheme is consistent
// with x'' = 3 a / 2 and converges to the wrong motion.
class VelocityVerletFullKick final : public Integrator {
 public:
  explicit VelocityVerletFullKick(bool first) : first_(first) {}
  [[nodiscard]] IntegratorTraits traits() const override { return {"velocity-verlet", 2, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    a_.resize(3, s.size());
    accelerations(system, t, s.x(), s.v(), a_);
    s.v() += (first_ ? h : h / 2) * a_;
    s.x() += h * s.v();
    accelerations(system, t + h, s.x(), s.v(), a_);
    s.v() += (first_ ? h / 2 : h) * a_;
  }

 private:
  bool first_;
  Matrix3X a_;
};

// Velocity Verlet that always reuses the end-of-step acceleration as the
// next step's first kick ("first same as last"), also when the force depends
// on v: that acceleration was taken at the half-step velocity, so the next
// first kick sees a(x', v_half) instead of a(x', v'). Still first order with
// damping, as the real scheme is, but with twice its error constant on the
// damped spring.
class VelocityVerletReusedForce final : public Integrator {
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
    s.v() += (h / 2) * a_;
    valid_ = true;  // the slip: the real scheme keeps it only for forces of x alone
  }

  void reset() override { valid_ = false; }

 private:
  Matrix3X a_;
  bool valid_ = false;
};

// Classical RK4 with one slip each, chosen by the constructor:
//   first_weight_third: b1 = 1/3 instead of 1/6; the weights sum to 7/6,
//     the scheme is not even consistent;
//   stage_time_at_start: k2 evaluated at t instead of t + h/2. Nothing that
//     depends on x and v alone can see it; a force of t is integrated with
//     the nodes (0, 0, 1/2, 1), whose sum b c = 1/3 is not 1/2: first order
//     on a driven spring.
class RungeKutta4Slip final : public Integrator {
 public:
  // weights_1_3_1_1: b = (1/6, 1/2, 1/6, 1/6) instead of (1/6, 1/3, 1/3,
  // 1/6). They still sum to 1 and satisfy sum b c = 1/2 and sum b c^2 = 1/3,
  // but sum b_i a_ij c_j = 1/8, not 1/6: exactly second order, which neither
  // a consistency check nor a smoke run notices.
  enum class Slip { first_weight_third, weights_1_3_1_1, stage_time_at_start };
  explicit RungeKutta4Slip(Slip slip) : slip_(slip) {}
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
    auto sx = sum_.x();
    auto sv = sum_.v();
    // The weights in units of 1/6: (1, 2, 2, 1), or the slip's.
    const Real b1 = slip_ == Slip::first_weight_third ? Real{2} : Real{1};
    const Real b2 = slip_ == Slip::weights_1_3_1_1 ? Real{3} : Real{2};
    const Real b3 = slip_ == Slip::weights_1_3_1_1 ? Real{1} : Real{2};
    const Real t2 = slip_ == Slip::stage_time_at_start ? t : t + h / 2;

    accelerations(system, t, x, v, a_);  // k1
    sx = b1 * v;
    sv = b1 * a_;
    xs = x + (h / 2) * v;
    vs = v + (h / 2) * a_;
    accelerations(system, t2, xs, vs, a_);  // k2
    sx += b2 * vs;
    sv += b2 * a_;
    xs = x + (h / 2) * vs;
    vs = v + (h / 2) * a_;
    accelerations(system, t + h / 2, xs, vs, a_);  // k3
    sx += b3 * vs;
    sv += b3 * a_;
    xs = x + h * vs;
    vs = v + h * a_;
    accelerations(system, t + h, xs, vs, a_);  // k4
    sx += vs;
    sv += a_;
    x += (h / 6) * sx;
    v += (h / 6) * sv;
  }

 private:
  Slip slip_;
  State stage_;
  State sum_;
  Matrix3X a_;
};

// Forest-Ruth with Verlet's own coefficients: three Verlet sub-steps of
// h/3 each instead of the triple jump's 1/(2 - 2^(1/3)), -2^(1/3)/(2 - 2^(1/3)),
// 1/(2 - 2^(1/3)). The composition is then just Verlet: second order.
class ForestRuthVerletCoefficients final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"forest-ruth", 4, 1, true}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    auto evaluate = [&](Real ti, ConstPoints x, ConstPoints v, Points a) { accelerations(system, ti, x, v, a); };
    for (int k = 0; k < 3; ++k) kernel_.step(system, s, t + k * h / 3, h / 3, evaluate);
  }

  void reset() override { kernel_.reset(); }

 private:
  BasicVerletKernel<Real> kernel_;
};

// Backward Euler with the force taken at the start of the step:
//   v' = v + h a(t, x, v),  x' = x + h v'.
// No longer implicit: it is symplectic Euler, which keeps the oscillator's
// energy (bounded, mean change small) where backward Euler loses it every
// step, and which leads in phase where backward Euler lags.
class BackwardEulerStartForce final : public Integrator {
 public:
  [[nodiscard]] IntegratorTraits traits() const override { return {"implicit-euler", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    a_.resize(3, s.size());
    accelerations(system, t, s.x(), s.v(), a_);
    s.v() += h * a_;
    s.x() += h * s.v();
  }

 private:
  Matrix3X a_;
};

// XPBD (one substep, 10 sweeps, springs only as constraints, every other
// force in the prediction) with one slip each, chosen by the constructor:
//   no_compliance: alpha~ = 0, plain PBD: every spring a rigid rod;
//   multiplier_not_accumulated: each sweep solves for its own dlambda as if
//     lambda were 0, so 10 sweeps apply about 10 times the spring's impulse
//     (invisible with 1 sweep: the gates run xpbd with 10);
//   velocity_from_prediction: v' = (x* - x) / h, the constraint corrections
//     left out of the velocity.
// Edge-list springs in the forces' order, as the real method sweeps them.
class XpbdSlip final : public Integrator {
 public:
  enum class Slip { no_compliance, multiplier_not_accumulated, velocity_from_prediction };
  explicit XpbdSlip(Slip slip) : slip_(slip) {}

  [[nodiscard]] IntegratorTraits traits() const override { return {"xpbd", 1, 1, false}; }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    springs_.clear();
    f_.setZero(3, s.size());
    const ForceInput in{t, s.x(), s.v(), system.masses()};
    for (const auto& force : system.forces()) {
      if (!force->append_springs(springs_)) force->accumulate(in, f_);
    }
    const auto& w = system.inverse_masses();
    x0_ = s.x();
    for (Index i = 0; i < s.size(); ++i) {
      if (w[i] != 0) s.x().col(i) += h * s.v().col(i) + h * h * w[i] * f_.col(i);
    }
    predicted_ = s.x();
    lambda_.assign(springs_.size(), 0);
    for (int sweep = 0; sweep < 10; ++sweep) {
      for (std::size_t c = 0; c < springs_.size(); ++c) {
        const Spring& sp = springs_[c];
        const Real wsum = w[sp.i] + w[sp.j];
        if (wsum == 0) continue;
        const Vec3 d = s.x().col(sp.j) - s.x().col(sp.i);
        const Real r = d.norm();
        const Vec3 u = d / r;
        const Real rate = u.dot((s.x().col(sp.j) - x0_.col(sp.j)) - (s.x().col(sp.i) - x0_.col(sp.i)));
        const Real a = sp.stiffness * h * h, b = sp.damping * h;
        const Real lambda = slip_ == Slip::multiplier_not_accumulated ? 0 : lambda_[c];
        const Real dl = slip_ == Slip::no_compliance
                            ? -(r - sp.rest_length) / wsum
                            : (-a * (r - sp.rest_length) - lambda - b * rate) / ((a + b) * wsum + 1);
        lambda_[c] += dl;
        s.x().col(sp.i) -= w[sp.i] * dl * u;
        s.x().col(sp.j) += w[sp.j] * dl * u;
      }
    }
    const Matrix3X& end = slip_ == Slip::velocity_from_prediction ? predicted_ : s.x();
    for (Index i = 0; i < s.size(); ++i) s.v().col(i) = w[i] != 0 ? Vec3((end.col(i) - x0_.col(i)) / h) : Vec3::Zero();
  }

 private:
  Slip slip_;
  std::vector<Spring> springs_;
  std::vector<Real> lambda_;
  Matrix3X f_, x0_, predicted_;
};

}  // namespace odeval::mutants

#pragma once
// Deliberately wrong forces for the gates' mutation tests, each a copy of the
// built-in force it mutates with one plausible slip. Their Jacobians follow
// the wrong force law, so that an implicit reference solves the mutated
// equations as well as it solves the real ones: what the gates then see is
// the physics, not a Newton iteration in trouble.

#include <odeval/core/force.hpp>
#include <odeval/core/forces/springs.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace odeval::mutants {

// The spring network with the damping sign of the course taken literally:
// on i the damping pushes along the rate of elongation,
//   f_i = (k (r - l) - nu ((v_j - v_i) . u)) u,
// so damping feeds the oscillation instead of draining it. The energy
// bookkeeping keeps the real formula (the power it believes is dissipated),
// as code that copied only the course's force would.
class CourseSignSpring final : public Force {
 public:
  explicit CourseSignSpring(std::vector<Spring> springs) : springs_(std::move(springs)) {
    for (const Spring& s : springs_) damped_ = damped_ || s.damping != 0;
  }

  [[nodiscard]] std::string describe() const override {
    return "damped springs, course sign (" + std::to_string(springs_.size()) + " edges)";
  }

  void accumulate(const ForceInput& in, Points f) const override {
    for (const Spring& s : springs_) {
      const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
      const Real r = d.norm();
      const Vec3 u = d / r;
      const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(u);
      const Vec3 fi = (s.stiffness * (r - s.rest_length) - s.damping * rate) * u;
      f.col(s.i) += fi;
      f.col(s.j) -= fi;
    }
  }

  [[nodiscard]] Real potential_energy(const ForceInput& in) const override {
    Real u = 0;
    for (const Spring& s : springs_) {
      const Real stretch = (in.x.col(s.j) - in.x.col(s.i)).norm() - s.rest_length;
      u += Real{0.5} * s.stiffness * stretch * stretch;
    }
    return u;
  }

  [[nodiscard]] Real dissipated_power(const ForceInput& in) const override {
    Real p = 0;
    for (const Spring& s : springs_) {
      if (s.damping == 0) continue;
      const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
      const Real rate = (in.v.col(s.j) - in.v.col(s.i)).dot(d) / d.norm();
      p += s.damping * rate * rate;
    }
    return p;
  }

  [[nodiscard]] bool velocity_dependent() const override { return damped_; }

  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override {
    for (const Spring& s : springs_) {
      const Vec3 d = in.x.col(s.j) - in.x.col(s.i);
      const Real r = d.norm();
      const Vec3 u = d / r;
      const Mat3 uu = u * u.transpose();
      const Mat3 I = Mat3::Identity();
      Mat3 K = s.stiffness * ((1 - s.rest_length / r) * I + (s.rest_length / r) * uu);
      if (s.damping != 0) {
        const Vec3 w = in.v.col(s.j) - in.v.col(s.i);
        const Mat3 P = I - uu;
        K -= (s.damping / r) * (u * (w.transpose() * P) + w.dot(u) * P);
        const Mat3 D = -s.damping * uu;
        sink.add_velocity_block(s.i, s.j, D);
        sink.add_velocity_block(s.i, s.i, -D);
        sink.add_velocity_block(s.j, s.i, D);
        sink.add_velocity_block(s.j, s.j, -D);
      }
      sink.add_position_block(s.i, s.j, K);
      sink.add_position_block(s.i, s.i, -K);
      sink.add_position_block(s.j, s.i, K);
      sink.add_position_block(s.j, s.j, -K);
    }
  }

  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override {
    return 4 * static_cast<Index>(springs_.size());
  }

 private:
  std::vector<Spring> springs_;
  bool damped_ = false;
};

// Gravitation that evaluates each pair once, as the real one does, but
// forgets the reaction: body i is pulled toward j, j feels nothing from i.
// Total force no longer sums to zero, so momentum drifts at first order in
// the pair force, whatever the integrator. The potential is the real one:
// the force no longer derives from it, which is part of the bug.
class OneSidedGravitation final : public Force {
 public:
  OneSidedGravitation(Real G, Real softening) : G_(G), eps_(softening) {}

  [[nodiscard]] std::string describe() const override { return "one-sided gravitation"; }

  void accumulate(const ForceInput& in, Points f) const override {
    const Index n = in.x.cols();
    const Real eps2 = eps_ * eps_;
    for (Index i = 0; i < n; ++i) {
      const Vec3 xi = in.x.col(i);
      const Real gmi = G_ * in.mass[i];
      Vec3 fi = Vec3::Zero();
      for (Index j = i + 1; j < n; ++j) {
        const Vec3 d = in.x.col(j) - xi;
        const Real s = d.squaredNorm() + eps2;
        fi += (gmi * in.mass[j] / (s * std::sqrt(s))) * d;
      }
      f.col(i) += fi;
    }
  }

  [[nodiscard]] Real potential_energy(const ForceInput& in) const override {
    const Index n = in.x.cols();
    const Real eps2 = eps_ * eps_;
    Real u = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = i + 1; j < n; ++j) {
        u -= G_ * in.mass[i] * in.mass[j] / std::sqrt((in.x.col(j) - in.x.col(i)).squaredNorm() + eps2);
      }
    }
    return u;
  }

  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override {
    // Only the rows of the body that is pulled: f_j does not depend on x_i.
    const Index n = in.x.cols();
    const Real eps2 = eps_ * eps_;
    for (Index i = 0; i < n; ++i) {
      for (Index j = i + 1; j < n; ++j) {
        const Vec3 d = in.x.col(j) - in.x.col(i);
        const Real s = d.squaredNorm() + eps2;
        const Real s32 = s * std::sqrt(s);
        const Mat3 K = (G_ * in.mass[i] * in.mass[j] / s32) * (Mat3::Identity() - (3 / s) * d * d.transpose());
        sink.add_position_block(i, j, K);
        sink.add_position_block(i, i, -K);
      }
    }
  }

  [[nodiscard]] Index jacobian_blocks(Index particles) const override { return particles * particles; }

 private:
  Real G_;
  Real eps_;
};

}  // namespace odeval::mutants

#pragma once
// A force model: one term of the total force f(x, v, t) on every particle,
// evaluated in scalar S.
//
// Forces are immutable once built and shared between copies of a system, so a
// ParticleSystem stays a cheap value type and may be read from several threads.

#include <odeval/core/real.hpp>

#include <string>
#include <vector>

namespace odeval {

template <class S>
struct BasicSpring;  // forces/springs.hpp

// Receives the 3 x 3 blocks of the force Jacobian: d f_row / d x_col and
// d f_row / d v_col. Blocks for the same (row, col) pair may arrive several
// times and are summed by the receiver.
template <class S>
class BasicJacobianSink {
 public:
  using Mat3 = typename Shapes<S>::Mat3;

  virtual ~BasicJacobianSink() = default;
  virtual void add_position_block(Index row, Index col, const Mat3& dfdx) = 0;
  virtual void add_velocity_block(Index row, Index col, const Mat3& dfdv) = 0;
  // Both blocks of one (row, col) at once: what a damped spring has, and a
  // receiver that sums them into one matrix (the implicit steps' I - W (cv D
  // + cx K)) writes each entry once instead of twice.
  virtual void add_blocks(Index row, Index col, const Mat3& dfdx, const Mat3& dfdv) {
    add_position_block(row, col, dfdx);
    add_velocity_block(row, col, dfdv);
  }
  // The four blocks of an interaction of i and j whose force on i depends on
  // x_j - x_i (and v_j - v_i) only, with f_j = -f_i (a spring, a
  // gravitational pair): d f_i / d x_j = K, d f_i / d x_i = -K,
  // d f_j / d x_i = K, d f_j / d x_j = -K, and the same with D for the
  // velocities (none when D is null), in that order. A receiver that forms one
  // combination of K and D (the implicit steps) forms it once, not four times.
  virtual void add_pair_blocks(Index i, Index j, const Mat3& K, const Mat3* D) {
    if (D) {
      add_blocks(i, j, K, *D);
      add_blocks(i, i, -K, -*D);
      add_blocks(j, i, K, *D);
      add_blocks(j, j, -K, -*D);
      return;
    }
    add_position_block(i, j, K);
    add_position_block(i, i, -K);
    add_position_block(j, i, K);
    add_position_block(j, j, -K);
  }
  // True when the receiver wants the definite part of the position
  // Jacobian where a force's exact one is indefinite (a compressed spring's
  // negative transverse stiffness, a damper's position derivative dropped), as
  // cloth codes build their step matrices: a quasi-Newton matrix that keeps
  // the implicit steps' linear systems definite.
  [[nodiscard]] virtual bool definite_part() const { return false; }
};

// What a force sees of the system at one instant.
template <class S>
struct BasicForceInput {
  S t;
  typename Shapes<S>::ConstPoints x;
  typename Shapes<S>::ConstPoints v;
  const typename Shapes<S>::VectorX& mass;
};

template <class S>
class BasicForce {
 public:
  using Scalar = S;
  using ForceInput = BasicForceInput<S>;
  using JacobianSink = BasicJacobianSink<S>;
  using Points = typename Shapes<S>::Points;
  using VectorX = typename Shapes<S>::VectorX;

  virtual ~BasicForce() = default;

  // Short description for manifests and messages, e.g. "uniform gravity".
  [[nodiscard]] virtual std::string describe() const = 0;

  // Adds this force to f (3 x N). Never overwrites: forces compose by summation.
  virtual void accumulate(const ForceInput& in, Points f) const = 0;

  // accumulate, then f.col(i) *= inverse_mass[i]: how the last force of an
  // acceleration evaluation is added. A force whose term is per particle
  // (uniform gravity) does both in one pass over f, with the same arithmetic
  // in the same order.
  virtual void accumulate_then_scale(const ForceInput& in, Points f, const VectorX& inverse_mass) const {
    accumulate(in, f);
    f.array().rowwise() *= inverse_mass.transpose().array();
  }

  // Potential energy of this force; zero for non-conservative terms.
  [[nodiscard]] virtual S potential_energy(const ForceInput& in) const = 0;

  // Power this force removes from the system: >= 0 for damping and drag,
  // zero for conservative terms, and signed for a driving force (negative
  // while it feeds energy in), so that E(t) + W(t) - E(0) = 0 along the
  // exact motion whatever the forces.
  [[nodiscard]] virtual S dissipated_power(const ForceInput& /*in*/) const { return 0; }

  // True when f depends on v: explicit kicks then see the velocity in hand and
  // the splitting methods lose their order (docs/integrators.md).
  [[nodiscard]] virtual bool velocity_dependent() const { return false; }

  // True when f depends on t explicitly (a driving force): the energy is then
  // not conserved, and the one-step map is affine in the state, not linear.
  [[nodiscard]] virtual bool time_dependent() const { return false; }

  // Where this force is a sum of springs.hpp's damped springs (a spring
  // network, grid springs): appends them to `out` in the force's own storage
  // order and returns true. Any other force appends nothing and returns
  // false. Position-based methods (xpbd.hpp) take these springs as distance
  // constraints and every other force as an external one.
  virtual bool append_springs(std::vector<BasicSpring<S>>& /*out*/) const { return false; }

  // Adds the analytic Jacobian blocks of this force.
  virtual void add_jacobian(const ForceInput& in, JacobianSink& sink) const = 0;

  // The number of (i, j) block pairs add_jacobian emits at most (used to
  // reserve sparse storage without a dense N^2 matrix).
  [[nodiscard]] virtual Index jacobian_blocks(Index particles) const = 0;
};

using JacobianSink = BasicJacobianSink<Real>;
using ForceInput = BasicForceInput<Real>;
using Force = BasicForce<Real>;

}  // namespace odeval

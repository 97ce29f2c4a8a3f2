#pragma once
// A network of damped springs. For the spring (i, j) with stiffness k, rest
// length l and damping nu, with d = x_j - x_i, r = |d|, u = d / r:
//   elastic on i:  f =  k (r - l) u              (a stretched spring pulls i toward j)
//   damping on i:  f =  nu ((v_j - v_i) . u) u    (resists the rate of elongation)
//   on j: the opposite of both, so the network's total force is zero.
// The course prints the damping term with the opposite sign; taken literally
// that injects energy (docs/physics.md), so the physical sign is used.
//   U = sum k/2 (r - l)^2,   dissipated power = sum nu ((v_j - v_i) . u)^2.

#include <odeval/core/force.hpp>

#include <vector>

namespace odeval {

template <class S>
struct BasicSpring {
  Index i;
  Index j;
  S stiffness;
  S rest_length;
  S damping = 0;
};

template <class S>
class BasicSpringNetwork final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;
  using Spring = BasicSpring<S>;

  // Throws std::invalid_argument naming the spring on a bad index, i == j, a
  // negative or non-finite k, l or nu.  `particles` bounds the indices.
  BasicSpringNetwork(std::vector<Spring> springs, Index particles);

  [[nodiscard]] const std::vector<Spring>& springs() const { return springs_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] S potential_energy(const ForceInput& in) const override;
  [[nodiscard]] S dissipated_power(const ForceInput& in) const override;
  [[nodiscard]] bool velocity_dependent() const override { return damped_; }
  // springs(), in their order.
  bool append_springs(std::vector<Spring>& out) const override {
    out.insert(out.end(), springs_.begin(), springs_.end());
    return true;
  }
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override;
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override {
    return 4 * static_cast<Index>(springs_.size());
  }

 private:
  std::vector<Spring> springs_;
  bool damped_ = false;
};

extern template class BasicSpringNetwork<float>;
extern template class BasicSpringNetwork<double>;
extern template class BasicSpringNetwork<long double>;

using Spring = BasicSpring<Real>;
using SpringNetwork = BasicSpringNetwork<Real>;

}  // namespace odeval

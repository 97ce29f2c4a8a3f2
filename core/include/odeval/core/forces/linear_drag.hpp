#pragma once
// Linear drag: f_i = -c v_i on every free particle; dissipated power c |v_i|^2.

#include <odeval/core/force.hpp>

namespace odeval {

template <class S>
class BasicLinearDrag final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;

  // Throws std::invalid_argument when c < 0 or non-finite.
  explicit BasicLinearDrag(S c);

  [[nodiscard]] S coefficient() const { return c_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] S potential_energy(const ForceInput& /*in*/) const override { return 0; }
  [[nodiscard]] S dissipated_power(const ForceInput& in) const override;
  [[nodiscard]] bool velocity_dependent() const override { return c_ != 0; }
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override;
  [[nodiscard]] Index jacobian_blocks(Index particles) const override { return particles; }

 private:
  S c_;
};

extern template class BasicLinearDrag<float>;
extern template class BasicLinearDrag<double>;
extern template class BasicLinearDrag<long double>;

using LinearDrag = BasicLinearDrag<Real>;

}  // namespace odeval

#pragma once
// Uniform gravity: f_i = m_i g.  Potential: -sum_i m_i g . x_i.

#include <odeval/core/force.hpp>

namespace odeval {

template <class S>
class BasicUniformGravity final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;
  using typename BasicForce<S>::VectorX;
  using Vec3 = typename Shapes<S>::Vec3;

  static Vec3 standard() { return {0, S(-9.81), 0}; }

  // Throws std::invalid_argument when g is not finite.
  explicit BasicUniformGravity(const Vec3& g = standard());

  [[nodiscard]] const Vec3& g() const { return g_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  void accumulate_then_scale(const ForceInput& in, Points f, const VectorX& inverse_mass) const override;
  [[nodiscard]] S potential_energy(const ForceInput& in) const override;
  void add_jacobian(const ForceInput& /*in*/, JacobianSink& /*sink*/) const override {}
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override { return 0; }

 private:
  Vec3 g_;
};

extern template class BasicUniformGravity<float>;
extern template class BasicUniformGravity<double>;
extern template class BasicUniformGravity<long double>;

using UniformGravity = BasicUniformGravity<Real>;

}  // namespace odeval

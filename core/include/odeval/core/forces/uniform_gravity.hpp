#pragma once
// Uniform gravity: f_i = m_i g.  Potential: -sum_i m_i g . x_i.

#include <odeval/core/force.hpp>

namespace odeval {

class UniformGravity final : public Force {
 public:
  static Vec3 standard() { return {0, Real{-9.81}, 0}; }

  // Throws std::invalid_argument when g is not finite.
  explicit UniformGravity(const Vec3& g = standard());

  [[nodiscard]] const Vec3& g() const { return g_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  void accumulate_then_scale(const ForceInput& in, Points f, const VectorX& inverse_mass) const override;
  [[nodiscard]] Real potential_energy(const ForceInput& in) const override;
  void add_jacobian(const ForceInput& /*in*/, JacobianSink& /*sink*/) const override {}
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override { return 0; }

 private:
  Vec3 g_;
};

}  // namespace odeval

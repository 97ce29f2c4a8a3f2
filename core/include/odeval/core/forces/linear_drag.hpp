#pragma once
// Linear drag: f_i = -c v_i on every free particle; dissipated power c |v_i|^2.

#include <odeval/core/force.hpp>

namespace odeval {

class LinearDrag final : public Force {
 public:
  // Throws std::invalid_argument when c < 0 or non-finite.
  explicit LinearDrag(Real c);

  [[nodiscard]] Real coefficient() const { return c_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] Real potential_energy(const ForceInput& /*in*/) const override { return 0; }
  [[nodiscard]] Real dissipated_power(const ForceInput& in) const override;
  [[nodiscard]] bool velocity_dependent() const override { return c_ != 0; }
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override;
  [[nodiscard]] Index jacobian_blocks(Index particles) const override { return particles; }

 private:
  Real c_;
};

}  // namespace odeval

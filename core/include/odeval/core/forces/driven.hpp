#pragma once
// A driving force: f_i = F cos(W t + phi) on each listed particle, the same
// vector amplitude F on all of them; nothing on the others.
//
// It depends on t alone, so it is what shows that an integrator evaluates
// each stage at its own time (rk4's t + h/2, a composition's sub-step times).
// It has no potential: the work it does on the particles is booked as a
// negative dissipated power, -F . v_i cos(W t + phi) summed over the listed
// particles, so that the energy budget E(t) + W(t) - E(0) stays zero along
// the exact motion.

#include <odeval/core/force.hpp>

#include <vector>

namespace odeval {

template <class S>
class BasicDrivenForce final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;
  using Vec3 = typename Shapes<S>::Vec3;

  // Throws std::invalid_argument when a particle index is outside
  // [0, particles) or listed twice, the list is empty, or F, W or phi is not
  // finite, or W < 0.
  BasicDrivenForce(std::vector<Index> driven, const Vec3& amplitude, S frequency, S phase, Index particles);

  [[nodiscard]] const std::vector<Index>& driven() const { return driven_; }
  [[nodiscard]] const Vec3& amplitude() const { return amplitude_; }
  [[nodiscard]] S frequency() const { return frequency_; }
  [[nodiscard]] S phase() const { return phase_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] S potential_energy(const ForceInput& /*in*/) const override { return 0; }
  // Signed: negative while the drive feeds energy in.
  [[nodiscard]] S dissipated_power(const ForceInput& in) const override;
  [[nodiscard]] bool time_dependent() const override { return frequency_ != 0 && !amplitude_.isZero(0); }
  void add_jacobian(const ForceInput& /*in*/, JacobianSink& /*sink*/) const override {}
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override { return 0; }

 private:
  std::vector<Index> driven_;
  Vec3 amplitude_;
  S frequency_;
  S phase_;
};

extern template class BasicDrivenForce<float>;
extern template class BasicDrivenForce<double>;
extern template class BasicDrivenForce<long double>;

using DrivenForce = BasicDrivenForce<Real>;

}  // namespace odeval

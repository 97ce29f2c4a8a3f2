#pragma once
// Newtonian gravitation between every pair of particles, optionally softened
// (Plummer):
//   f_i = sum_j G m_i m_j (x_j - x_i) / (|x_j - x_i|^2 + eps^2)^{3/2}
//   U   = -sum_{i<j} G m_i m_j / sqrt(|x_j - x_i|^2 + eps^2)
// Each pair is evaluated once and applied to both bodies (Newton's third law),
// so total momentum is conserved to roundoff: N(N-1)/2 pair evaluations, by
// the loops of pairwise.hpp.

#include <odeval/core/force.hpp>

namespace odeval {

template <class S>
class BasicGravitation final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;

  static constexpr S kSI = S(6.67e-11);  // G in m^3 kg^-1 s^-2

  // Throws std::invalid_argument when G <= 0 or softening < 0 (or non-finite).
  explicit BasicGravitation(S G = kSI, S softening = 0);

  [[nodiscard]] S G() const { return G_; }
  [[nodiscard]] S softening() const { return eps_; }

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] S potential_energy(const ForceInput& in) const override;
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override;
  [[nodiscard]] Index jacobian_blocks(Index particles) const override { return particles * particles; }

 private:
  S G_;
  S eps_;
};

extern template class BasicGravitation<float>;
extern template class BasicGravitation<double>;
extern template class BasicGravitation<long double>;

using Gravitation = BasicGravitation<Real>;

}  // namespace odeval

#include <odeval/problems/frequency_bound.hpp>

#include <cmath>

namespace odeval {

namespace {

// Accumulates the absolute row sums of M^{-1/2} K M^{-1/2}, K = -df/dx, over
// free particles. Blocks for one (row, col) pair may arrive several times;
// summing their absolute values separately only loosens the bound (triangle
// inequality), so it stays an upper bound.
class RowSumSink final : public JacobianSink {
 public:
  explicit RowSumSink(const ParticleSystem& system) : system_(system), row_sums_(VectorX::Zero(3 * system.size())) {}

  void add_position_block(Index row, Index col, const Mat3& dfdx) override {
    if (system_.pinned(row) || system_.pinned(col)) return;
    const Real scale = 1 / std::sqrt(system_.masses()[row] * system_.masses()[col]);
    for (Index a = 0; a < 3; ++a) row_sums_[3 * row + a] += scale * dfdx.row(a).cwiseAbs().sum();
  }
  void add_velocity_block(Index /*row*/, Index /*col*/, const Mat3& /*dfdv*/) override {}

  [[nodiscard]] Real max_row_sum() const { return row_sums_.size() == 0 ? 0 : row_sums_.maxCoeff(); }

 private:
  const ParticleSystem& system_;
  VectorX row_sums_;
};

}  // namespace

Real max_frequency_bound(const ParticleSystem& system, const State& state, Real t) {
  RowSumSink sink(system);
  system.add_jacobian(t, state, sink);
  return std::sqrt(sink.max_row_sum());
}

}  // namespace odeval

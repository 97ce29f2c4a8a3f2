#pragma once
// Phase-space state X = (x, v) of N particles in 3-D, in scalar S.
//
// Stored as one contiguous buffer of 6N scalars: all positions (3 x N,
// column per particle), then all velocities. The layout lets a reference
// solver wrap the state as its own vector without copying, and keeps every
// integrator update a pair of dense vector operations.

#include <odeval/core/real.hpp>

#include <utility>

namespace odeval {

template <class S>
class BasicState {
 public:
  using Scalar = S;
  using PointsMap = typename Shapes<S>::PointsMap;
  using ConstPointsMap = typename Shapes<S>::ConstPointsMap;
  using VectorX = typename Shapes<S>::VectorX;

  BasicState() = default;
  explicit BasicState(Index particles) : n_(particles), data_(VectorX::Zero(6 * particles)) {}
  // From a whole 6N buffer (positions, then velocities); its size must be a
  // multiple of 6.
  explicit BasicState(VectorX data) : n_(data.size() / 6), data_(std::move(data)) {}

  [[nodiscard]] Index size() const { return n_; }

  [[nodiscard]] PointsMap x() { return {data_.data(), 3, n_}; }
  [[nodiscard]] ConstPointsMap x() const { return {data_.data(), 3, n_}; }
  [[nodiscard]] PointsMap v() { return {data_.data() + 3 * n_, 3, n_}; }
  [[nodiscard]] ConstPointsMap v() const { return {data_.data() + 3 * n_, 3, n_}; }

  // The whole 6N buffer: positions, then velocities.
  [[nodiscard]] VectorX& data() { return data_; }
  [[nodiscard]] const VectorX& data() const { return data_; }

  // Resizes (zeroing) only when the particle count changes, so that buffers
  // reused across steps never allocate once they exist.
  void resize(Index particles) {
    if (particles != n_) {
      n_ = particles;
      data_.setZero(6 * particles);
    }
  }

  [[nodiscard]] bool all_finite() const { return data_.allFinite(); }

  friend bool operator==(const BasicState& a, const BasicState& b) { return a.n_ == b.n_ && a.data_ == b.data_; }

 private:
  Index n_ = 0;
  VectorX data_;
};

using State = BasicState<Real>;

}  // namespace odeval

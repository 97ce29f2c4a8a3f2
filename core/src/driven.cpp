#include <odeval/core/forces/driven.hpp>

#include <odeval/core/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace odeval {

template <class S>
BasicDrivenForce<S>::BasicDrivenForce(std::vector<Index> driven, const Vec3& amplitude, S frequency, S phase,
                                      Index particles)
    : driven_(std::move(driven)), amplitude_(amplitude), frequency_(frequency), phase_(phase) {
  if (driven_.empty()) throw std::invalid_argument("driven force: expected at least one particle, got none");
  std::vector<Index> sorted = driven_;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    if (sorted[k] < 0 || sorted[k] >= particles) {
      throw std::invalid_argument("driven force: particle " + std::to_string(sorted[k]) + " is outside [0, " +
                                  std::to_string(particles) + ")");
    }
    if (k > 0 && sorted[k] == sorted[k - 1]) {
      throw std::invalid_argument("driven force: particle " + std::to_string(sorted[k]) +
                                  " is listed twice; expected distinct particles");
    }
  }
  if (!amplitude_.allFinite()) throw std::invalid_argument("driven force: expected a finite amplitude F");
  if (!std::isfinite(frequency_) || frequency_ < 0) {
    throw std::invalid_argument("driven force: frequency W: expected a finite value >= 0, got " +
                                number_text(frequency_, 17));
  }
  if (!std::isfinite(phase_)) {
    throw std::invalid_argument("driven force: phase phi: expected a finite value, got " + number_text(phase_, 17));
  }
}

template <class S>
std::string BasicDrivenForce<S>::describe() const {
  return "driven force F = (" + number_text(amplitude_.x(), 17) + ", " + number_text(amplitude_.y(), 17) + ", " +
         number_text(amplitude_.z(), 17) + ") cos(" + number_text(frequency_, 17) + " t + " + number_text(phase_, 17) +
         ") on " + std::to_string(driven_.size()) + (driven_.size() == 1 ? " particle" : " particles");
}

template <class S>
void BasicDrivenForce<S>::accumulate(const ForceInput& in, Points f) const {
  const Vec3 force = amplitude_ * std::cos(frequency_ * in.t + phase_);
  for (Index i : driven_) f.col(i) += force;
}

template <class S>
S BasicDrivenForce<S>::dissipated_power(const ForceInput& in) const {
  S power = 0;
  for (Index i : driven_) power += amplitude_.dot(in.v.col(i));
  return -power * std::cos(frequency_ * in.t + phase_);
}

template class BasicDrivenForce<float>;
template class BasicDrivenForce<double>;
template class BasicDrivenForce<long double>;

}  // namespace odeval

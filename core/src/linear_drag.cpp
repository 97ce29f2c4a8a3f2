#include <odeval/core/forces/linear_drag.hpp>

#include <odeval/core/number_text.hpp>

#include <cmath>
#include <stdexcept>

namespace odeval {

template <class S>
BasicLinearDrag<S>::BasicLinearDrag(S c) : c_(c) {
  if (!std::isfinite(c) || c < 0) {
    throw std::invalid_argument("drag coefficient: expected a finite value >= 0, got " + number_text(c, 17));
  }
}

template <class S>
std::string BasicLinearDrag<S>::describe() const {
  return "linear drag c = " + number_text(c_, 17);
}

template <class S>
void BasicLinearDrag<S>::accumulate(const ForceInput& in, Points f) const {
  f -= c_ * in.v;
}

template <class S>
S BasicLinearDrag<S>::dissipated_power(const ForceInput& in) const {
  return c_ * in.v.squaredNorm();
}

template <class S>
void BasicLinearDrag<S>::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  const typename Shapes<S>::Mat3 D = -c_ * Shapes<S>::Mat3::Identity();
  for (Index i = 0; i < in.x.cols(); ++i) sink.add_velocity_block(i, i, D);
}

template class BasicLinearDrag<float>;
template class BasicLinearDrag<double>;
template class BasicLinearDrag<long double>;

}  // namespace odeval

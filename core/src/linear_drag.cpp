#include <odeval/core/forces/linear_drag.hpp>

#include "text.hpp"

#include <cmath>
#include <stdexcept>

namespace odeval {

LinearDrag::LinearDrag(Real c) : c_(c) {
  if (!std::isfinite(c) || c < 0) {
    throw std::invalid_argument("drag coefficient: expected a finite value >= 0, got " + detail::number(c));
  }
}

std::string LinearDrag::describe() const { return "linear drag c = " + detail::number(c_); }

void LinearDrag::accumulate(const ForceInput& in, Points f) const { f -= c_ * in.v; }

Real LinearDrag::dissipated_power(const ForceInput& in) const { return c_ * in.v.squaredNorm(); }

void LinearDrag::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  const Mat3 D = -c_ * Mat3::Identity();
  for (Index i = 0; i < in.x.cols(); ++i) sink.add_velocity_block(i, i, D);
}

}  // namespace odeval

#include <odeval/core/forces/uniform_gravity.hpp>

#include <odeval/core/number_text.hpp>

#include <stdexcept>

namespace odeval {

template <class S>
BasicUniformGravity<S>::BasicUniformGravity(const Vec3& g) : g_(g) {
  if (!g.allFinite()) throw std::invalid_argument("uniform gravity g: expected finite components");
}

template <class S>
std::string BasicUniformGravity<S>::describe() const {
  return "uniform gravity g = (" + number_text(g_.x(), 17) + ", " + number_text(g_.y(), 17) + ", " +
         number_text(g_.z(), 17) + ")";
}

template <class S>
void BasicUniformGravity<S>::accumulate(const ForceInput& in, Points f) const {
  f.noalias() += g_ * in.mass.transpose();
}

namespace {

// (f + m g) / m column by column on plain pointers, the columns of f at
// stride fs; Contiguous fixes it at 3 (every State), so the index arithmetic
// folds. Eigen addresses a strided view's columns by their run-time stride.
template <bool Contiguous, class S>
void add_and_scale(const typename Shapes<S>::Vec3& g, const typename Shapes<S>::VectorX& mass,
                   const typename Shapes<S>::VectorX& inverse_mass, S* __restrict f, Index fs) {
  if constexpr (Contiguous) fs = 3;
  const S* m = mass.data();
  const S* w = inverse_mass.data();
  for (Index i = 0; i < mass.size(); ++i) {
    S* p = f + fs * i;
    p[0] = (p[0] + g.x() * m[i]) * w[i];
    p[1] = (p[1] + g.y() * m[i]) * w[i];
    p[2] = (p[2] + g.z() * m[i]) * w[i];
  }
}

}  // namespace

template <class S>
void BasicUniformGravity<S>::accumulate_then_scale(const ForceInput& in, Points f, const VectorX& inverse_mass) const {
  // (f + m g) / m as accumulate and the scaling compute it, in one pass.
  if (f.outerStride() == 3) {
    add_and_scale<true, S>(g_, in.mass, inverse_mass, f.data(), 3);
  } else {
    add_and_scale<false, S>(g_, in.mass, inverse_mass, f.data(), f.outerStride());
  }
}

template <class S>
S BasicUniformGravity<S>::potential_energy(const ForceInput& in) const {
  return -(g_.transpose() * in.x * in.mass)(0);
}

template class BasicUniformGravity<float>;
template class BasicUniformGravity<double>;
template class BasicUniformGravity<long double>;

}  // namespace odeval

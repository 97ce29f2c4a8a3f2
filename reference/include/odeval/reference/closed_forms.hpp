#pragma once
// Closed-form solutions of the model problems (docs/references.md), exact to
// roundoff. Each is a plain parameter struct with `at(t)`, the state at time t
// when the initial data are given at t = 0, in scalar S: double (what the
// studies compare with) and long double (which measures the double
// evaluation's own rounding error). The constructors of the problem catalog
// turn them into ExactSolution functions of a whole State.
//
// Every `at` throws std::invalid_argument on parameters outside the stated
// domain (a non-positive mass, a negative damping, non-finite data, Kepler data
// that are not an elliptic orbit).

#include <odeval/core/real.hpp>

#include <utility>

namespace odeval::closed_form {

// 1-D oscillator  m xi'' + c xi' + k xi = 0,  m > 0, k >= 0, c >= 0 (c = 0: harmonic).
// With gamma = c / (2m), w0^2 = k / m and D = w0^2 - gamma^2 (formed as
// (w0 - gamma)(w0 + gamma) so that it is exact near critical damping):
//   xi(t) = e^{-gamma t} [xi0 C(t) + (v0 + gamma xi0) S(t)],
//   v(t)  = e^{-gamma t} [v0 C(t) - (gamma v0 + w0^2 xi0) S(t)],
// with C = cos(w t), S = sin(w t) / w, w = sqrt(D) (under-damped, D > 0),
// C = 1, S = t (critical, D = 0), and C = cosh(s t), S = sinh(s t) / s,
// s = sqrt(-D) (over-damped, D < 0). The three forms meet continuously at
// D = 0, and the over-damped one is evaluated as
//   e^{-gamma t} cosh(s t) = e^{-(gamma - s) t} (1 + e^{-2 s t}) / 2,
//   e^{-gamma t} sinh(s t) = -e^{-(gamma - s) t} expm1(-2 s t) / 2,
// with gamma - s = w0^2 / (gamma + s): no overflow, no cancellation.
template <class S>
struct BasicOscillator1D {
  S k, m, c, xi0, v0;
  // (xi, v) at time t from t = 0.
  [[nodiscard]] std::pair<S, S> at(S t) const;
};

// The same oscillator driven:  m xi'' + c xi' + k xi = F cos(W t + phi),
// off resonance when undamped (k != m W^2 if c = 0). With D = k - m W^2,
// B = c W and theta = W t + phi, the steady state is
//   xi_p(t) = F (D cos theta + B sin theta) / (D^2 + B^2),
//   v_p(t)  = F W (B cos theta - D sin theta) / (D^2 + B^2),
// and the transient is the free oscillator started at (xi0 - xi_p(0),
// v0 - v_p(0)): xi = xi_p + the free oscillator's xi, likewise v.
template <class S>
struct BasicDrivenOscillator1D {
  S k, m, c, F, W, phi, xi0, v0;
  // (xi, v) at time t from t = 0.
  [[nodiscard]] std::pair<S, S> at(S t) const;
};

// Free fall and projectile with optional linear drag:  m x'' = m g - c x',
// m > 0, c >= 0. With b = c / m and z = b t:
//   v(t) = v0 e^{-z} + g t phi1(z),
//   x(t) = x0 + v0 t phi1(z) + g t^2 phi2(z),
//   phi1(z) = (1 - e^{-z}) / z = -expm1(-z) / z,
//   phi2(z) = (e^{-z} - 1 + z) / z^2 (a Taylor series for |z| < 1),
// so that small c t (and c = 0: phi1 = 1, phi2 = 1/2) lose no digits.
template <class S>
struct BasicProjectile {
  using Vec3 = typename Shapes<S>::Vec3;
  Vec3 g;
  S m, c;
  Vec3 x0, v0;
  // (x, v) at time t from t = 0.
  [[nodiscard]] std::pair<Vec3, Vec3> at(S t) const;
};

// Relative two-body Kepler orbit  q'' = -mu q / |q|^3  (mu = G (m1 + m2)),
// elliptic (energy v0^2/2 - mu/|q0| < 0, angular momentum q0 x v0 != 0),
// from (q0, v0) at t = 0. Semi-major axis a = -mu / (2 energy), mean motion
// n = sqrt(mu / a^3). Kepler's equation in the eccentric-anomaly increment x,
//   x - (e cos E0) sin x + (e sin E0) (1 - cos x) = n t,
//   e cos E0 = 1 - |q0| / a,   e sin E0 = q0 . v0 / sqrt(mu a),
// (valid for circular orbits too, where E0 is undefined) is solved by
// safeguarded Newton iteration to machine precision after reducing n t modulo
// 2 pi; then the Lagrange f and g functions give
//   q = f q0 + g v0,  v = f' q0 + g' v0.
template <class S>
struct BasicKeplerOrbit {
  using Vec3 = typename Shapes<S>::Vec3;
  S mu;
  Vec3 q0, v0;
  // (q, v) at time t from t = 0.
  [[nodiscard]] std::pair<Vec3, Vec3> at(S t) const;
};

extern template struct BasicOscillator1D<double>;
extern template struct BasicOscillator1D<long double>;
extern template struct BasicDrivenOscillator1D<double>;
extern template struct BasicDrivenOscillator1D<long double>;
extern template struct BasicProjectile<double>;
extern template struct BasicProjectile<long double>;
extern template struct BasicKeplerOrbit<double>;
extern template struct BasicKeplerOrbit<long double>;

using Oscillator1D = BasicOscillator1D<Real>;
using DrivenOscillator1D = BasicDrivenOscillator1D<Real>;
using Projectile = BasicProjectile<Real>;
using KeplerOrbit = BasicKeplerOrbit<Real>;

// The same closed form in scalar T, every parameter converted from its double.
template <class T>
[[nodiscard]] BasicOscillator1D<T> scalar_cast(const Oscillator1D& o) {
  return {T(o.k), T(o.m), T(o.c), T(o.xi0), T(o.v0)};
}
template <class T>
[[nodiscard]] BasicDrivenOscillator1D<T> scalar_cast(const DrivenOscillator1D& o) {
  return {T(o.k), T(o.m), T(o.c), T(o.F), T(o.W), T(o.phi), T(o.xi0), T(o.v0)};
}
template <class T>
[[nodiscard]] BasicProjectile<T> scalar_cast(const Projectile& p) {
  return {p.g.template cast<T>(), T(p.m), T(p.c), p.x0.template cast<T>(), p.v0.template cast<T>()};
}
template <class T>
[[nodiscard]] BasicKeplerOrbit<T> scalar_cast(const KeplerOrbit& k) {
  return {T(k.mu), k.q0.template cast<T>(), k.v0.template cast<T>()};
}

}  // namespace odeval::closed_form

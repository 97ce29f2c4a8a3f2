#include <odeval/reference/closed_forms.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace odeval::closed_form {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

template <class V>
bool finite(const V& v) {
  return v.allFinite();
}

// phi2(z) = (e^{-z} - 1 + z) / z^2 = sum_k (-z)^k / (k + 2)!. The series is
// used for |z| < 1, where the closed expression cancels; 18 terms bring the
// truncation below 1/20! < 1e-18 there.
// In long double (epsilon 1.1e-19) 18 terms would leave up to 1/20! / phi2(1)
// = 1.1e-18 of phi2: 22 terms leave at most 1/24! / phi2(1) = 4.5e-24.
template <class S>
S phi2(S z) {
  if (std::abs(z) < 1) {
    constexpr int kTerms = sizeof(S) > sizeof(double) ? 22 : 18;
    S sum = 0;
    // Horner from the last term: coefficient of (-z)^k is 1 / (k + 2)!.
    for (int k = kTerms - 1; k >= 0; --k) sum = 1 / S(k + 2) * (1 - z * sum);
    // The loop builds 1/2! (1 - z/3 (1 - z/4 (...))) = sum (-z)^k / (k+2)!.
    return sum;
  }
  return (std::expm1(-z) + z) / (z * z);
}

}  // namespace

template <class S>
std::pair<S, S> BasicOscillator1D<S>::at(S t) const {
  require(std::isfinite(m) && m > 0, "Oscillator1D: mass must be finite and > 0");
  require(std::isfinite(k) && k >= 0, "Oscillator1D: stiffness must be finite and >= 0");
  require(std::isfinite(c) && c >= 0, "Oscillator1D: damping must be finite and >= 0");
  require(std::isfinite(xi0) && std::isfinite(v0), "Oscillator1D: initial data must be finite");

  const S w0sq = k / m;
  const S w0 = std::sqrt(w0sq);
  const S gamma = c / (2 * m);
  // (w0 - gamma)(w0 + gamma) rather than w0^2 - gamma^2: exact sign and small
  // relative error of D close to critical damping.
  const S D = (w0 - gamma) * (w0 + gamma);

  S ec = 0;  // e^{-gamma t} C(t)
  S es = 0;  // e^{-gamma t} S(t)
  if (D > 0) {
    const S w = std::sqrt(D);
    const S decay = std::exp(-gamma * t);
    ec = decay * std::cos(w * t);
    es = decay * std::sin(w * t) / w;  // sin(w t) / w -> t smoothly as w -> 0
  } else if (D == 0) {
    const S decay = std::exp(-gamma * t);
    ec = decay;
    es = decay * t;
  } else {
    const S s = std::sqrt(-D);
    const S slow = w0sq / (gamma + s);  // gamma - s without cancellation
    const S envelope = std::exp(-slow * t);
    const S e2 = std::expm1(-2 * s * t);
    ec = envelope * (2 + e2) / 2;
    es = -envelope * e2 / (2 * s);  // -> t as s -> 0
  }
  const S xi = ec * xi0 + (v0 + gamma * xi0) * es;
  const S v = ec * v0 - (gamma * v0 + w0sq * xi0) * es;
  return {xi, v};
}

template <class S>
std::pair<S, S> BasicDrivenOscillator1D<S>::at(S t) const {
  require(std::isfinite(F) && std::isfinite(W) && std::isfinite(phi),
          "DrivenOscillator1D: the drive F cos(W t + phi) must be finite");
  const S D = k - m * W * W;
  const S B = c * W;
  const S Z = D * D + B * B;
  require(Z > 0, "DrivenOscillator1D: undamped and driven at resonance (k = m W^2): no bounded closed form");
  const auto steady = [&](S tau) {
    const S theta = W * tau + phi;
    const S cs = std::cos(theta);
    const S sn = std::sin(theta);
    return std::pair<S, S>{F * (D * cs + B * sn) / Z, F * W * (B * cs - D * sn) / Z};
  };
  const auto [xp0, vp0] = steady(0);
  const auto [xh, vh] = BasicOscillator1D<S>{k, m, c, xi0 - xp0, v0 - vp0}.at(t);
  const auto [xp, vp] = steady(t);
  return {xh + xp, vh + vp};
}

template <class S>
std::pair<typename Shapes<S>::Vec3, typename Shapes<S>::Vec3> BasicProjectile<S>::at(S t) const {
  require(std::isfinite(m) && m > 0, "Projectile: mass must be finite and > 0");
  require(std::isfinite(c) && c >= 0, "Projectile: drag coefficient must be finite and >= 0");
  require(finite(g) && finite(x0) && finite(v0), "Projectile: g, x0 and v0 must be finite");

  const S z = (c / m) * t;
  const S p1 = z == 0 ? S{1} : -std::expm1(-z) / z;
  const S p2 = phi2(z);
  const Vec3 x = x0 + (t * p1) * v0 + (t * t * p2) * g;
  const Vec3 v = std::exp(-z) * v0 + (t * p1) * g;
  return {x, v};
}

template <class S>
std::pair<typename Shapes<S>::Vec3, typename Shapes<S>::Vec3> BasicKeplerOrbit<S>::at(S t) const {
  require(std::isfinite(mu) && mu > 0, "KeplerOrbit: mu must be finite and > 0");
  require(finite(q0) && finite(v0), "KeplerOrbit: q0 and v0 must be finite");
  const S r0 = q0.norm();
  require(r0 > 0, "KeplerOrbit: q0 must not be the origin");
  const S energy = v0.squaredNorm() / 2 - mu / r0;
  require(energy < 0, "KeplerOrbit: the orbit is not elliptic (energy >= 0)");
  require(q0.cross(v0).squaredNorm() > 0, "KeplerOrbit: radial orbit (zero angular momentum) collides");

  const S a = -mu / (2 * energy);
  const S n = std::sqrt(mu / (a * a * a));
  const S sqrt_mu_a = std::sqrt(mu * a);
  const S ecos = 1 - r0 / a;              // e cos E0
  const S esin = q0.dot(v0) / sqrt_mu_a;  // e sin E0

  // Reduce the mean-anomaly increment to [-pi, pi]: the f and g functions are
  // 2 pi periodic in x except for g's time term, which uses the reduced time.
  constexpr S two_pi = 2 * std::numbers::pi_v<S>;
  const S M = std::remainder(n * t, two_pi);
  const S t_reduced = M / n;

  // F(x) = x - ecos sin x + esin (1 - cos x) - M is increasing (F' = r / a >=
  // 1 - e > 0) and |F(x) - x + M| <= 2 e < 2, so the root lies in (M - 2, M + 2):
  // Newton steps that leave the bracket are replaced by bisection.
  auto one_minus_cos = [](S x) {
    const S s = std::sin(x / 2);
    return 2 * s * s;
  };
  S lo = M - 2;
  S hi = M + 2;
  S x = M;
  constexpr int kMaxIterations = 100;
  constexpr S eps = std::numeric_limits<S>::epsilon();
  for (int it = 0; it < kMaxIterations; ++it) {
    const S F = x - ecos * std::sin(x) + esin * one_minus_cos(x) - M;
    if (F == 0) break;
    if (F < 0) {
      lo = x;
    } else {
      hi = x;
    }
    const S dF = 1 - ecos * std::cos(x) + esin * std::sin(x);
    S next = x - F / dF;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    const bool converged = std::abs(next - x) <= 2 * eps * std::max(S{1}, std::abs(x));
    x = next;
    if (converged) break;
  }

  const S sx = std::sin(x);
  const S omc = one_minus_cos(x);
  const S r = a * (1 - ecos * std::cos(x) + esin * sx);
  const S f = 1 - (a / r0) * omc;
  const S g = t_reduced - (x - sx) / n;
  const S fdot = -sqrt_mu_a * sx / (r * r0);
  const S gdot = 1 - (a / r) * omc;
  return {f * q0 + g * v0, fdot * q0 + gdot * v0};
}

template struct BasicOscillator1D<double>;
template struct BasicOscillator1D<long double>;
template struct BasicDrivenOscillator1D<double>;
template struct BasicDrivenOscillator1D<long double>;
template struct BasicProjectile<double>;
template struct BasicProjectile<long double>;
template struct BasicKeplerOrbit<double>;
template struct BasicKeplerOrbit<long double>;

}  // namespace odeval::closed_form

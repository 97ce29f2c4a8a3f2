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

bool finite(const Vec3& v) { return v.allFinite(); }

// phi2(z) = (e^{-z} - 1 + z) / z^2 = sum_k (-z)^k / (k + 2)!. The series is
// used for |z| < 1, where the closed expression cancels; 18 terms bring the
// truncation below 1/20! < 1e-18 there.
Real phi2(Real z) {
  if (std::abs(z) < 1) {
    constexpr int kTerms = 18;
    Real sum = 0;
    // Horner from the last term: coefficient of (-z)^k is 1 / (k + 2)!.
    for (int k = kTerms - 1; k >= 0; --k) sum = 1 / Real(k + 2) * (1 - z * sum);
    // The loop builds 1/2! (1 - z/3 (1 - z/4 (...))) = sum (-z)^k / (k+2)!.
    return sum;
  }
  return (std::expm1(-z) + z) / (z * z);
}

}  // namespace

std::pair<Real, Real> Oscillator1D::at(Real t) const {
  require(std::isfinite(m) && m > 0, "Oscillator1D: mass must be finite and > 0");
  require(std::isfinite(k) && k >= 0, "Oscillator1D: stiffness must be finite and >= 0");
  require(std::isfinite(c) && c >= 0, "Oscillator1D: damping must be finite and >= 0");
  require(std::isfinite(xi0) && std::isfinite(v0), "Oscillator1D: initial data must be finite");

  const Real w0sq = k / m;
  const Real w0 = std::sqrt(w0sq);
  const Real gamma = c / (2 * m);
  // (w0 - gamma)(w0 + gamma) rather than w0^2 - gamma^2: exact sign and small
  // relative error of D close to critical damping.
  const Real D = (w0 - gamma) * (w0 + gamma);

  Real ec = 0;  // e^{-gamma t} C(t)
  Real es = 0;  // e^{-gamma t} S(t)
  if (D > 0) {
    const Real w = std::sqrt(D);
    const Real decay = std::exp(-gamma * t);
    ec = decay * std::cos(w * t);
    es = decay * std::sin(w * t) / w;  // sin(w t) / w -> t smoothly as w -> 0
  } else if (D == 0) {
    const Real decay = std::exp(-gamma * t);
    ec = decay;
    es = decay * t;
  } else {
    const Real s = std::sqrt(-D);
    const Real slow = w0sq / (gamma + s);  // gamma - s without cancellation
    const Real envelope = std::exp(-slow * t);
    const Real e2 = std::expm1(-2 * s * t);
    ec = envelope * (2 + e2) / 2;
    es = -envelope * e2 / (2 * s);  // -> t as s -> 0
  }
  const Real xi = ec * xi0 + (v0 + gamma * xi0) * es;
  const Real v = ec * v0 - (gamma * v0 + w0sq * xi0) * es;
  return {xi, v};
}

std::pair<Vec3, Vec3> Projectile::at(Real t) const {
  require(std::isfinite(m) && m > 0, "Projectile: mass must be finite and > 0");
  require(std::isfinite(c) && c >= 0, "Projectile: drag coefficient must be finite and >= 0");
  require(finite(g) && finite(x0) && finite(v0), "Projectile: g, x0 and v0 must be finite");

  const Real z = (c / m) * t;
  const Real p1 = z == 0 ? Real{1} : -std::expm1(-z) / z;
  const Real p2 = phi2(z);
  const Vec3 x = x0 + (t * p1) * v0 + (t * t * p2) * g;
  const Vec3 v = std::exp(-z) * v0 + (t * p1) * g;
  return {x, v};
}

std::pair<Vec3, Vec3> KeplerOrbit::at(Real t) const {
  require(std::isfinite(mu) && mu > 0, "KeplerOrbit: mu must be finite and > 0");
  require(finite(q0) && finite(v0), "KeplerOrbit: q0 and v0 must be finite");
  const Real r0 = q0.norm();
  require(r0 > 0, "KeplerOrbit: q0 must not be the origin");
  const Real energy = v0.squaredNorm() / 2 - mu / r0;
  require(energy < 0, "KeplerOrbit: the orbit is not elliptic (energy >= 0)");
  require(q0.cross(v0).squaredNorm() > 0, "KeplerOrbit: radial orbit (zero angular momentum) collides");

  const Real a = -mu / (2 * energy);
  const Real n = std::sqrt(mu / (a * a * a));
  const Real sqrt_mu_a = std::sqrt(mu * a);
  const Real ecos = 1 - r0 / a;              // e cos E0
  const Real esin = q0.dot(v0) / sqrt_mu_a;  // e sin E0

  // Reduce the mean-anomaly increment to [-pi, pi]: the f and g functions are
  // 2 pi periodic in x except for g's time term, which uses the reduced time.
  constexpr Real two_pi = 2 * std::numbers::pi_v<Real>;
  const Real M = std::remainder(n * t, two_pi);
  const Real t_reduced = M / n;

  // F(x) = x - ecos sin x + esin (1 - cos x) - M is increasing (F' = r / a >=
  // 1 - e > 0) and |F(x) - x + M| <= 2 e < 2, so the root lies in (M - 2, M + 2):
  // Newton steps that leave the bracket are replaced by bisection.
  auto one_minus_cos = [](Real x) {
    const Real s = std::sin(x / 2);
    return 2 * s * s;
  };
  Real lo = M - 2;
  Real hi = M + 2;
  Real x = M;
  constexpr int kMaxIterations = 100;
  constexpr Real eps = std::numeric_limits<Real>::epsilon();
  for (int it = 0; it < kMaxIterations; ++it) {
    const Real F = x - ecos * std::sin(x) + esin * one_minus_cos(x) - M;
    if (F == 0) break;
    if (F < 0) {
      lo = x;
    } else {
      hi = x;
    }
    const Real dF = 1 - ecos * std::cos(x) + esin * std::sin(x);
    Real next = x - F / dF;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    const bool converged = std::abs(next - x) <= 2 * eps * std::max(Real{1}, std::abs(x));
    x = next;
    if (converged) break;
  }

  const Real sx = std::sin(x);
  const Real omc = one_minus_cos(x);
  const Real r = a * (1 - ecos * std::cos(x) + esin * sx);
  const Real f = 1 - (a / r0) * omc;
  const Real g = t_reduced - (x - sx) / n;
  const Real fdot = -sqrt_mu_a * sx / (r * r0);
  const Real gdot = 1 - (a / r) * omc;
  return {f * q0 + g * v0, fdot * q0 + gdot * v0};
}

}  // namespace odeval::closed_form

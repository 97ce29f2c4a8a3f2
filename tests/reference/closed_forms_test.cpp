// The closed forms themselves: each satisfies its ODE (checked by finite
// differences of at() in t), has the right initial values and invariants,
// and the damped oscillator is continuous across critical damping.

#include <odeval/reference/closed_forms.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace odeval::closed_form {
namespace {

constexpr Real kPi = std::numbers::pi_v<Real>;

// Fourth-order central difference of f at t with step h.
// (Returns a value, not an Eigen expression that would outlive its operands.)
template <class F>
auto derivative(const F& f, Real t, Real h) -> std::decay_t<decltype(f(t))> {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

// --- oscillator ---

struct OscillatorCase {
  Real k, m, c;
};

class OscillatorOde : public ::testing::TestWithParam<OscillatorCase> {};

TEST_P(OscillatorOde, SatisfiesItsOdeAndInitialValues) {
  const auto [k, m, c] = GetParam();
  const Oscillator1D o{k, m, c, 0.8, -1.3};
  const auto [xi0, v0] = o.at(0);
  EXPECT_DOUBLE_EQ(xi0, 0.8);
  EXPECT_DOUBLE_EQ(v0, -1.3);
  // The problem's rate: w0, or the drag rate c / m without a spring.
  const Real w0 = k > 0 ? std::sqrt(k / m) : c / m;
  const Real h = 1e-3 / w0;
  // Scales: amplitude ~ |xi0| + |v0| / w0; residual of m xi'' + c xi' + k xi
  // against the size of its largest term. The difference error is O(h^4 w0^5)
  // ~ 1e-12 relative; 1e-8 leaves room for roundoff / h.
  const Real amplitude = 0.8 + 1.3 / w0;
  for (const Real t : {0.1, 0.77, 2.3, 5.9, 13.1}) {
    const Real ts = t / w0;
    const Real xi = o.at(ts).first;
    const Real v = o.at(ts).second;
    const Real dxi = derivative([&](Real s) { return o.at(s).first; }, ts, h);
    const Real dv = derivative([&](Real s) { return o.at(s).second; }, ts, h);
    EXPECT_NEAR(dxi, v, 1e-8 * w0 * amplitude) << "t = " << ts;
    const Real scale = k * amplitude + c * w0 * amplitude;
    EXPECT_NEAR(m * dv + c * v + k * xi, 0, 1e-8 * scale) << "t = " << ts;
  }
}

INSTANTIATE_TEST_SUITE_P(Regimes, OscillatorOde,
                         ::testing::Values(OscillatorCase{4, 1, 0},      // harmonic
                                           OscillatorCase{4, 1, 0.6},    // under-damped
                                           OscillatorCase{4, 1, 4},      // critical: c = 2 sqrt(k m)
                                           OscillatorCase{4, 1, 10},     // over-damped
                                           OscillatorCase{2, 0.5, 1e3},  // strongly over-damped
                                           OscillatorCase{0, 1, 0.5}));  // no spring: drag only

TEST(Oscillator, HarmonicMatchesCosineAndSine) {
  const Real k = 9, m = 1, w = 3;
  const Oscillator1D o{k, m, 0, 0.5, 2};
  for (const Real t : {0.0, 0.3, 1.7, 10.0, 100.0}) {
    const auto [xi, v] = o.at(t);
    EXPECT_NEAR(xi, 0.5 * std::cos(w * t) + 2 / w * std::sin(w * t), 1e-14 * (1 + w * t));
    EXPECT_NEAR(v, -0.5 * w * std::sin(w * t) + 2 * std::cos(w * t), 1e-14 * w * (1 + w * t));
  }
}

TEST(Oscillator, CriticalDampingMatchesItsOwnFormula) {
  // k = m = 1, c = 2: w0 = gamma = 1 exactly, D = 0.
  const Oscillator1D o{1, 1, 2, 0.5, -0.25};
  for (const Real t : {0.0, 0.5, 3.0, 20.0}) {
    const auto [xi, v] = o.at(t);
    // xi = (xi0 + (v0 + xi0) t) e^{-t}
    EXPECT_NEAR(xi, (0.5 + 0.25 * t) * std::exp(-t), 1e-15);
    EXPECT_NEAR(v, (0.25 - 0.5 - 0.25 * t) * std::exp(-t), 1e-15);
  }
}

TEST(Oscillator, ContinuousAcrossCriticalDamping) {
  // At c = c_crit (1 +- delta) the solution moves by O(delta) from the
  // critical one: |d xi / d c| <= t^2 |...| stays O(1) over these times. A
  // formula with 1 / (r1 - r2) loses ~ eps / delta and fails this for the
  // smallest delta.
  const Real k = 1, m = 1, c_crit = 2;
  const Oscillator1D critical{k, m, c_crit, 1, 0.5};
  for (const Real delta : {1e-4, 1e-8, 1e-12}) {
    const Oscillator1D under{k, m, c_crit * (1 - delta), 1, 0.5};
    const Oscillator1D over{k, m, c_crit * (1 + delta), 1, 0.5};
    for (const Real t : {0.1, 1.0, 4.0, 12.0}) {
      const auto [x0, v0] = critical.at(t);
      const auto [xu, vu] = under.at(t);
      const auto [xo, vo] = over.at(t);
      const Real bound = 10 * delta * (1 + t * t) + 1e-15;
      EXPECT_NEAR(xu, x0, bound) << "delta " << delta << " t " << t;
      EXPECT_NEAR(xo, x0, bound) << "delta " << delta << " t " << t;
      EXPECT_NEAR(vu, v0, bound) << "delta " << delta << " t " << t;
      EXPECT_NEAR(vo, v0, bound) << "delta " << delta << " t " << t;
    }
  }
}

TEST(Oscillator, OverDampedLongTimesStayFinite) {
  // cosh(s t) alone overflows at s t > 710; the product with e^{-gamma t} does not.
  const Oscillator1D o{1, 1, 100, 1, 0};
  const Real t = 1e4;  // s t = 5e5
  const auto [xi, v] = o.at(t);
  EXPECT_TRUE(std::isfinite(xi));
  EXPECT_TRUE(std::isfinite(v));
  // Slow mode e^{-(gamma - s) t}, gamma - s = w0^2 / (gamma + s) ~ 0.01.
  const Real slow = 1 / (50 + std::sqrt(2499.0));
  EXPECT_NEAR(xi / std::exp(-slow * t), (50 + std::sqrt(2499.0)) / (2 * std::sqrt(2499.0)), 1e-6);
}

TEST(Oscillator, RejectsBadParameters) {
  EXPECT_THROW((void)(Oscillator1D{1, 0, 0, 1, 0}.at(1)), std::invalid_argument);
  EXPECT_THROW((void)(Oscillator1D{1, -1, 0, 1, 0}.at(1)), std::invalid_argument);
  EXPECT_THROW((void)(Oscillator1D{-1, 1, 0, 1, 0}.at(1)), std::invalid_argument);
  EXPECT_THROW((void)(Oscillator1D{1, 1, -0.1, 1, 0}.at(1)), std::invalid_argument);
  EXPECT_THROW((void)(Oscillator1D{1, 1, 0, NAN, 0}.at(1)), std::invalid_argument);
}

// --- projectile ---

TEST(Projectile, WithoutDragIsTheParabola) {
  const Projectile p{Vec3(0, -9.81, 0), 2, 0, Vec3(1, 2, 3), Vec3(4, 5, -6)};
  for (const Real t : {0.0, 0.5, 2.0, 7.0}) {
    const auto [x, v] = p.at(t);
    const Vec3 xe = Vec3(1, 2, 3) + t * Vec3(4, 5, -6) + 0.5 * t * t * Vec3(0, -9.81, 0);
    const Vec3 ve = Vec3(4, 5, -6) + t * Vec3(0, -9.81, 0);
    EXPECT_LE((x - xe).norm(), 1e-14 * (1 + xe.norm()));
    EXPECT_LE((v - ve).norm(), 1e-14 * (1 + ve.norm()));
  }
}

TEST(Projectile, ModerateDragMatchesTheTextbookFormula) {
  // b t of order 1: the direct expressions are accurate there.
  const Vec3 g(0, -9.81, 0), x0(0, 1, 0), v0(10, 10, 0);
  const Real m = 1, c = 0.5, b = c / m;
  const Projectile p{g, m, c, x0, v0};
  for (const Real t : {0.7, 2.0, 6.0}) {
    const auto [x, v] = p.at(t);
    const Real e = std::exp(-b * t);
    const Vec3 ve = v0 * e + g * (1 - e) / b;
    const Vec3 xe = x0 + (v0 - g / b) * (1 - e) / b + g * t / b;
    EXPECT_LE((x - xe).norm(), 1e-13 * xe.norm());
    EXPECT_LE((v - ve).norm(), 1e-13 * ve.norm());
  }
}

TEST(Projectile, TinyDragIsAccurate) {
  // c t = 1e-12: the answer differs from the parabola by ~ c t^3 g / 6, which
  // the naive (1 - e^{-bt}) / b formulas would bury under ~ eps / (b t) noise.
  const Vec3 g(0, -9.81, 0), x0 = Vec3::Zero(), v0(3, 4, 0);
  const Real m = 1, c = 1e-12, t = 1;
  const auto [x, v] = Projectile{g, m, c, x0, v0}.at(t);
  // Series to second order in b: x = x0 + v0 (t - b t^2/2) + g (t^2/2 - b t^3/6).
  const Vec3 xe = x0 + v0 * (t - c * t * t / 2) + g * (t * t / 2 - c * t * t * t / 6);
  const Vec3 ve = v0 * (1 - c * t) + g * (t - c * t * t / 2);
  EXPECT_LE((x - xe).norm(), 1e-15 * 10);
  EXPECT_LE((v - ve).norm(), 1e-15 * 10);
}

TEST(Projectile, SatisfiesItsOde) {
  const Vec3 g(0, -9.81, 0);
  const Real m = 2, c = 0.3;
  const Projectile p{g, m, c, Vec3(0, 1, 0), Vec3(5, 8, 1)};
  const Real h = 1e-3;
  for (const Real t : {0.1, 0.9, 1.2, 3.7}) {  // straddles the series / direct switch at b t = 1
    const auto [x, v] = p.at(t);
    const Vec3 dx = derivative([&](Real s) { return p.at(s).first; }, t, h);
    const Vec3 dv = derivative([&](Real s) { return p.at(s).second; }, t, h);
    EXPECT_LE((dx - v).norm(), 1e-9 * 10);
    EXPECT_LE((m * dv - (m * g - c * v)).norm(), 1e-9 * m * 10);
  }
}

TEST(Projectile, RejectsBadParameters) {
  EXPECT_THROW((void)(Projectile{Vec3::Zero(), 0, 0, Vec3::Zero(), Vec3::Zero()}.at(1)), std::invalid_argument);
  EXPECT_THROW((void)(Projectile{Vec3::Zero(), 1, -1, Vec3::Zero(), Vec3::Zero()}.at(1)), std::invalid_argument);
}

// --- Kepler ---

Real energy(Real mu, const Vec3& q, const Vec3& v) { return v.squaredNorm() / 2 - mu / q.norm(); }

TEST(Kepler, EccentricOrbitConservesEnergyAndAngularMomentum) {
  const Real mu = 1, e = 0.6;
  const Vec3 q0(1 - e, 0, 0), v0(0, std::sqrt((1 + e) / (1 - e)), 0);
  const KeplerOrbit orbit{mu, q0, v0};
  const Real E0 = energy(mu, q0, v0);  // -1/2 for a = 1
  EXPECT_NEAR(E0, -0.5, 1e-15);
  const Vec3 h0 = q0.cross(v0);
  for (int k = 0; k <= 400; ++k) {
    const Real t = 10 * 2 * kPi * k / 397.0;
    const auto [q, v] = orbit.at(t);
    EXPECT_NEAR(energy(mu, q, v), E0, 1e-14) << "t = " << t;
    EXPECT_LE((q.cross(v) - h0).norm(), 1e-14) << "t = " << t;
    // Between pericentre and apocentre: r in [a (1 - e), a (1 + e)].
    EXPECT_GE(q.norm(), 1 - e - 1e-14);
    EXPECT_LE(q.norm(), 1 + e + 1e-14);
  }
}

TEST(Kepler, PeriodicWithPeriodTwoPiAndApocentreAtHalfPeriod) {
  const Real e = 0.6;
  const Vec3 q0(1 - e, 0, 0), v0(0, std::sqrt((1 + e) / (1 - e)), 0);
  const KeplerOrbit orbit{1, q0, v0};
  for (const int n : {1, 3, 10}) {
    const auto [q, v] = orbit.at(n * 2 * kPi);
    EXPECT_LE((q - q0).norm(), 1e-13 * n);
    EXPECT_LE((v - v0).norm(), 1e-13 * n);
  }
  const auto [qa, va] = orbit.at(kPi);
  EXPECT_LE((qa - Vec3(-(1 + e), 0, 0)).norm(), 1e-14);
  EXPECT_NEAR(va.y(), -std::sqrt((1 - e) / (1 + e)), 1e-14);
}

TEST(Kepler, SatisfiesItsOde) {
  const Real mu = 2.5;
  const KeplerOrbit orbit{mu, Vec3(1, 0.2, -0.1), Vec3(0.3, 1.1, 0.4)};
  ASSERT_LT(energy(mu, orbit.q0, orbit.v0), 0);
  const Real h = 1e-3;
  for (const Real t : {0.05, 1.3, 4.4, 17.2, 90.0}) {
    const auto [q, v] = orbit.at(t);
    const Vec3 dq = derivative([&](Real s) { return orbit.at(s).first; }, t, h);
    const Vec3 dv = derivative([&](Real s) { return orbit.at(s).second; }, t, h);
    EXPECT_LE((dq - v).norm(), 1e-9) << "t = " << t;
    EXPECT_LE((dv + mu * q / std::pow(q.norm(), 3)).norm(), 1e-8) << "t = " << t;
  }
}

TEST(Kepler, CircularOrbitTurnsUniformly) {
  // r = 2, mu = 8: v = sqrt(mu / r) = 2, n = sqrt(mu / r^3) = 1.
  const KeplerOrbit orbit{8, Vec3(2, 0, 0), Vec3(0, 2, 0)};
  for (const Real t : {0.3, 2.0, 31.0, 1000.0}) {
    const auto [q, v] = orbit.at(t);
    EXPECT_LE((q - 2 * Vec3(std::cos(t), std::sin(t), 0)).norm(), 1e-14 * (1 + t));
    EXPECT_LE((v - 2 * Vec3(-std::sin(t), std::cos(t), 0)).norm(), 1e-14 * (1 + t));
  }
}

TEST(Kepler, RejectsNonEllipticData) {
  EXPECT_THROW((void)(KeplerOrbit{1, Vec3(1, 0, 0), Vec3(0, 1.5, 0)}.at(1)), std::invalid_argument);  // hyperbolic
  EXPECT_THROW((void)(KeplerOrbit{1, Vec3(1, 0, 0), Vec3(0, std::sqrt(2.0), 0)}.at(1)),
               std::invalid_argument);                                                                // parabolic
  EXPECT_THROW((void)(KeplerOrbit{0, Vec3(1, 0, 0), Vec3(0, 0.5, 0)}.at(1)), std::invalid_argument);  // mu = 0
  EXPECT_THROW((void)(KeplerOrbit{1, Vec3::Zero(), Vec3(0, 0.5, 0)}.at(1)), std::invalid_argument);   // at the origin
  EXPECT_THROW((void)(KeplerOrbit{1, Vec3(1, 0, 0), Vec3(0.5, 0, 0)}.at(1)), std::invalid_argument);  // radial
}

// The relative orbit q0 = (0.4, 0, 0), v0 = (0, 2, 0), mu = 1 (e = 0.6, a = 1:
// the eccentric orbit of the studies) at two times of its 10-period output
// grid, against the same solution computed independently with mpmath at 40
// digits (Kepler's equation by findroot, the f and g functions). The closed
// form's error is its mean anomaly's rounding carried along the orbit: n t
// rounds by eps n t, and n by 1.5 eps through a, so q errs by about
// 2.5 eps (n t) |v| / n: 3.4e-17 in long double, 7e-14 in double (measured
// 5.7e-14 at the end of the 10th period), the error the studies measure as
// the closed form's own.
TEST(Kepler, InLongDoubleTheEccentricOrbitMeetsAnIndependentHighPrecisionSolution) {
  struct Expected {
    Real t;
    long double qx, qy, vx, vy;
  };
  const Expected cases[] = {
      {31.267035888808365, 0.3356916686018848033834188L, -0.2822550350972914179837825L, 0.8044479286926902486633679L,
       1.706746324801950992191024L},
      {62.831853071795855, 0.4000000000000000222044605L, -7.142746938192091016574352e-14L,
       2.232108418185028194865669e-13L, 2.0L},
  };
  const Real e = 0.6;
  const KeplerOrbit orbit{1, Vec3(1 - e, 0, 0), Vec3(0, std::sqrt((1 + e) / (1 - e)), 0)};
  const BasicKeplerOrbit<long double> extended = scalar_cast<long double>(orbit);
  for (const Expected& c : cases) {
    SCOPED_TRACE(c.t);
    const auto [q, v] = extended.at(c.t);
    EXPECT_NEAR(static_cast<double>(q.x() - c.qx), 0, 5e-17);
    EXPECT_NEAR(static_cast<double>(q.y() - c.qy), 0, 5e-17);
    EXPECT_NEAR(static_cast<double>(v.x() - c.vx), 0, 5e-17);
    EXPECT_NEAR(static_cast<double>(v.y() - c.vy), 0, 5e-17);
    const auto [qd, vd] = orbit.at(c.t);
    EXPECT_NEAR(static_cast<double>(qd.y() - c.qy), 0, 1e-13);
  }
}

}  // namespace
}  // namespace odeval::closed_form

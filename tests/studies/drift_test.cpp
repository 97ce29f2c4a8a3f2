// The drift classes on runs whose energy law is known exactly: on the
// harmonic oscillator explicit Euler multiplies the energy by 1 + (h w)^2 a
// step, rk4 by 1 - (h w)^6 / 72 + (h w)^8 / 576, backward Euler by
// 1 / (1 + (h w)^2); the symplectic methods keep a modified energy.
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/drift.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace odeval {

using execution::builtin_integrator;
using execution::RunControl;
using output::column;
using output::Table;
using runs::classify_envelope;
using runs::DriftCase;
using runs::DriftClass;
using runs::DriftResult;
using runs::DriftSettings;
using runs::EnvelopeFit;
using runs::run_drift;
using runs::theoretical_energy_rate;
namespace {

// The rate of log(E / E0) of a method whose energy factor per step is g.
Real rate_of(Real g, Real h) { return std::log(g) / h; }

TEST(DriftClass, AGeometricLawIsExponentialOnceItsExponentReachesAQuarter) {
  // E = E0 e^{r t} with r span = 0.38: e^x - 1 still looks nearly linear
  // (log-log slope in [1, 1.21]), but log(E / E0) is a line in t.
  std::vector<Real> t, e, y;
  const Real e0 = 0.5, r = 0.002, span = 188.5;
  for (int i = 1; i <= 240; ++i) {
    t.push_back(span * i / 240);
    y.push_back(r * t.back());
    e.push_back(e0 * std::expm1(y.back()));
  }
  const EnvelopeFit f = classify_envelope(t, e, y, e0);
  EXPECT_EQ(f.kind, DriftClass::exponential);
  EXPECT_NEAR(f.rate, r, 1e-9);
  // The same law over a span 20 times shorter: |r| span = 0.019, secular.
  for (auto& x : t) x /= 20;
  for (std::size_t i = 0; i < t.size(); ++i) {
    y[i] = r * t[i];
    e[i] = e0 * std::expm1(y[i]);
  }
  const EnvelopeFit g = classify_envelope(t, e, y, e0);
  EXPECT_EQ(g.kind, DriftClass::secular);
  EXPECT_NEAR(g.exponent, 1.0, 0.05);
}

TEST(DriftClass, ALinearGrowthOfTheEnergyIsSecularEvenWhenItIsLarge) {
  // E = E0 (1 + 0.5 t / span): log(E / E0) is concave in t, the power law
  // t^1 is exact.
  std::vector<Real> t, e, y;
  const Real e0 = 0.5, span = 100;
  for (int i = 1; i <= 240; ++i) {
    t.push_back(span * i / 240);
    e.push_back(e0 * 0.5 * t.back() / span);
    y.push_back(std::log1p(0.5 * t.back() / span));
  }
  const EnvelopeFit f = classify_envelope(t, e, y, e0);
  EXPECT_EQ(f.kind, DriftClass::secular);
  EXPECT_NEAR(f.exponent, 1.0, 0.05);
}

TEST(Drift, ExplicitEulerOnTheSpringIsExponentialAtTheTheoreticalRate) {
  // 30 periods at h w = 0.002 and 0.003: h w^2 t = 0.38 and 0.57, where
  // e^x - 1 still looks linear; the energy doubles (the divergence
  // threshold) only at h w^2 t = ln 2.
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.dts = {0.002 / w, 0.003 / w};
  s.periods = 30;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("explicit-euler")}, s, RunControl{2});
  ASSERT_EQ(r.cases.size(), 2u);
  for (const DriftCase& c : r.cases) {
    const Real theory = rate_of(1 + c.dt * w * c.dt * w, c.dt);
    ASSERT_FALSE(c.diverged) << "dt = " << c.dt;
    EXPECT_EQ(c.fit.kind, DriftClass::exponential) << "dt = " << c.dt;
    EXPECT_NEAR(c.fit.rate / theory, 1, 0.05) << "dt = " << c.dt;
    ASSERT_TRUE(c.theoretical_rate);
    EXPECT_NEAR(*c.theoretical_rate / theory, 1, 1e-9);  // log1p against log(1 + x)
  }
  const Table t = r.summary_table();
  EXPECT_NEAR(std::get<Real>(t.rows[0][column(t, "theoretical_rate")]) / rate_of(1 + 4e-6, 0.002), 1, 1e-9);
}

TEST(Drift, ADivergedRunSaysHowItsErrorGrewBeforeTheDivergence) {
  // At dt = 0.1 the energy doubles by t = ln 2 / 0.0995 = 7, out of 300
  // periods: a handful of the run's samples, so the steps before it are
  // sampled again.
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("explicit-euler")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const DriftCase& c = r.cases[0];
  EXPECT_EQ(c.fit.kind, DriftClass::diverged);
  ASSERT_TRUE(c.growth_before_divergence);
  EXPECT_EQ(c.growth_before_divergence->kind, DriftClass::exponential);
  const Real theory = rate_of(1 + c.dt * w * c.dt * w, c.dt);
  EXPECT_NEAR(c.growth_before_divergence->rate / theory, 1, 0.05);
  const Table t = r.summary_table();
  const std::string status = std::get<std::string>(t.rows[0][column(t, "status")]);
  EXPECT_EQ(status.rfind("diverged at t = ", 0), 0u) << status;
  // Its energy passes half the scale while the mass is still within 1000
  // scales: the status says which blow-up ended the run.
  EXPECT_NE(status.find(" (an energy gain past half the energy scale, positions in range)"), std::string::npos)
      << status;
  EXPECT_NE(status.find("; exponential at rate "), std::string::npos) << status;
  EXPECT_NE(status.find(" before it"), std::string::npos) << status;
}

TEST(Drift, Rk4LosesEnergyGeometricallyButSlowlyEnoughToBeSecular) {
  // 300 periods at h w = 0.1: |r| span = 1885 (h w)^5 / 72 ~ 2.6e-4.
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("rk4")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const DriftCase& c = r.cases[0];
  const Real x = c.dt * w;
  const Real theory = rate_of(1 - std::pow(x, 6) / 72 + std::pow(x, 8) / 576, c.dt);
  EXPECT_EQ(c.fit.kind, DriftClass::secular);
  EXPECT_LT(std::abs(theory) * (c.t_end - p.t0), 0.25);
  EXPECT_NEAR(c.fit.rate / theory, 1, 0.05);
  EXPECT_NEAR(c.fit.exponent, 1, 0.1);
}

TEST(Drift, BackwardEulerDecaysExponentiallyAndTheSymplecticMethodsStayBounded) {
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.dts = {0.05 / w};
  s.periods = 20;
  s.position_error = false;
  const DriftResult r = run_drift({p},
                                  {builtin_integrator("implicit-euler"), builtin_integrator("symplectic-euler"),
                                   builtin_integrator("symplectic-euler-x"), builtin_integrator("velocity-verlet"),
                                   builtin_integrator("forest-ruth")},
                                  s, RunControl{2});
  ASSERT_EQ(r.cases.size(), 5u);
  const DriftCase& be = r.cases[0];
  EXPECT_EQ(be.fit.kind, DriftClass::exponential);
  EXPECT_NEAR(be.fit.rate / rate_of(1 / (1 + be.dt * w * be.dt * w), be.dt), 1, 0.05);
  for (std::size_t i = 1; i < r.cases.size(); ++i) {
    EXPECT_EQ(r.cases[i].fit.kind, DriftClass::bounded) << r.cases[i].integrator;
    ASSERT_TRUE(r.cases[i].theoretical_rate);
    EXPECT_EQ(*r.cases[i].theoretical_rate, 0);
  }
}

TEST(Drift, BackwardEulersDecayIsFittedBeforeItsEnergyReachesRounding) {
  // 300 periods at h w = 0.1: the energy is down to 1e-11 of the scale by
  // t ~ 250; after that the spring's coordinate (10 + xi) cannot resolve xi
  // and the energy sits at rounding, with no log to take.
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("implicit-euler")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const DriftCase& c = r.cases[0];
  EXPECT_EQ(c.fit.kind, DriftClass::exponential);
  EXPECT_NEAR(c.fit.rate / rate_of(1 / (1 + c.dt * w * c.dt * w), c.dt), 1, 0.05);
}

// xpbd with s substeps is backward Euler in each on one spring (one sweep
// solves a single linear constraint exactly), so its energy factor a step is
// (1 + (h w / s)^2)^-s; the full linearised backward Euler is backward
// Euler on the linear force. Both have an expected class, and it is theirs.
TEST(Drift, XpbdAndTheLinearisedBackwardEulerDecayAtTheirTheoreticalRates) {
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.position_error = false;
  const DriftResult r = run_drift({p},
                                  {builtin_integrator("implicit-euler-linear-full"), builtin_integrator("xpbd"),
                                   builtin_integrator("xpbd:substeps=10,iterations=1")},
                                  s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 3u);
  const Real substeps[] = {1, 1, 10};
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const DriftCase& c = r.cases[i];
    SCOPED_TRACE(c.integrator);
    const Real hs = c.dt / substeps[i];
    const Real theory = substeps[i] * rate_of(1 / (1 + hs * w * hs * w), c.dt);
    ASSERT_TRUE(c.theoretical_rate);
    EXPECT_NEAR(*c.theoretical_rate / theory, 1, 1e-12);
    ASSERT_TRUE(c.expected_class);
    EXPECT_EQ(*c.expected_class, DriftClass::exponential);
    EXPECT_EQ(c.fit.kind, DriftClass::exponential);
    EXPECT_NEAR(c.fit.rate / theory, 1, 0.05);
  }
}

TEST(Drift, TheTheoreticalRateIsKnownOnlyOnTheUndampedOscillator) {
  EXPECT_TRUE(theoretical_energy_rate(make_problem("spring"), "explicit-euler", 0.1));
  EXPECT_FALSE(theoretical_energy_rate(make_problem("spring-damped-under"), "explicit-euler", 0.1));
  EXPECT_FALSE(theoretical_energy_rate(make_problem("spring-driven"), "explicit-euler", 0.1));
  EXPECT_FALSE(theoretical_energy_rate(make_problem("kepler-circular"), "explicit-euler", 0.1));
  EXPECT_FALSE(theoretical_energy_rate(make_problem("spring"), "some-plugin", 0.1));
  EXPECT_FALSE(theoretical_energy_rate(make_problem("spring"), "xpbd-of-a-plugin", 0.1));
}

}  // namespace
}  // namespace odeval

// The order-fit rule and the drift classifier on series whose answer is known
// by construction.
#include <odeval/studies/drift.hpp>
#include <odeval/studies/fit.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace odeval {
namespace {

std::vector<Real> ladder(int n) {
  std::vector<Real> dts;
  for (int k = 0; k < n; ++k) dts.push_back(std::ldexp(0.1, -k));
  return dts;
}

TEST(OrderFit, RecoversAPurePowerLaw) {
  const auto dts = ladder(6);
  std::vector<Real> e;
  for (Real h : dts) e.push_back(0.3 * h * h * h);
  const OrderFit f = fit_order(dts, e, std::vector<bool>(6, true));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 3.0, 1e-12);
  EXPECT_EQ(f.why, "coarser than the 4 finest: 0,1");
}

TEST(OrderFit, LeavesOutTheRoundoffFloorAndSaysSo) {
  // Fourth order down to a plateau at 5e-10, with the floor at 1e-9: the
  // three finest points (5.9e-10 and the plateau) are out.
  const auto dts = ladder(8);
  std::vector<Real> e;
  for (Real h : dts) e.push_back(std::max(100 * std::pow(h, 4), 5e-10));
  OrderFitRule rule;
  rule.floor = 1e-9;
  const OrderFit f = fit_order(dts, e, std::vector<bool>(8, true), rule);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 4.0, 1e-9);
  EXPECT_NE(f.why.find("at the roundoff floor"), std::string::npos) << f.why;
  EXPECT_FALSE(f.used.back());
}

TEST(OrderFit, LeavesOutPreAsymptoticAndDivergedPoints) {
  const auto dts = ladder(7);
  std::vector<Real> e = {NAN, 0.2, 0.04, 0.01, 0.0025, 0.000625, 0.00015625};
  std::vector<bool> valid = {false, true, true, true, true, true, true};
  const OrderFit f = fit_order(dts, e, valid);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 2.0, 1e-9);
  EXPECT_NE(f.why.find("diverged: 0"), std::string::npos) << f.why;
  EXPECT_NE(f.why.find("pre-asymptotic: 1"), std::string::npos) << f.why;
}

TEST(OrderFit, ReportsWhenNoRangeRemains) {
  const OrderFit f = fit_order({0.1, 0.05}, {1.0, 0.5}, {true, true});
  EXPECT_FALSE(f.ok);
  EXPECT_TRUE(std::isnan(f.order));
}

std::vector<Real> times(int n, Real span) {
  std::vector<Real> t;
  for (int i = 1; i <= n; ++i) t.push_back(span * i / n + 0.01 * std::sin(i));
  return t;
}

TEST(DriftClass, OscillatingErrorIsBounded) {
  const auto t = times(400, 500);
  std::vector<Real> e;
  for (Real x : t) e.push_back(1e-3 * (1 + std::sin(0.7 * x)));
  EXPECT_EQ(classify_envelope(t, e).kind, DriftClass::bounded);
}

TEST(DriftClass, LinearGrowthIsSecularWithExponentOne) {
  const auto t = times(400, 500);
  std::vector<Real> e;
  for (Real x : t) e.push_back(1e-6 * x * (1.5 + std::sin(0.7 * x)) / 2.5);
  const EnvelopeFit f = classify_envelope(t, e);
  EXPECT_EQ(f.kind, DriftClass::secular);
  EXPECT_NEAR(f.exponent, 1.0, 0.1);
}

TEST(DriftClass, ExponentialGrowthIsExponentialWithItsRate) {
  const auto t = times(400, 100);
  std::vector<Real> e;
  for (Real x : t) e.push_back(1e-8 * std::exp(0.2 * x));
  const EnvelopeFit f = classify_envelope(t, e);
  EXPECT_EQ(f.kind, DriftClass::exponential);
  EXPECT_NEAR(f.rate, 0.2, 0.01);
}

}  // namespace
}  // namespace odeval

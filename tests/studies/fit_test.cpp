// The order-fit rule and the drift classifier on series whose answer is known
// by construction.
#include <odeval/runs/drift.hpp>
#include <odeval/runs/fit.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace odeval {

using runs::classify_envelope;
using runs::DriftClass;
using runs::EnvelopeFit;
using runs::fit_order;
using runs::LadderPoint;
using runs::LeftOut;
using runs::OrderFit;
using runs::OrderFitRule;
using runs::rounding_level;
namespace {

// A ladder dt = 0.1 / 2^k with errors e(dt); every point valid and not rounding.
std::vector<LadderPoint> ladder(int n, Real (*e)(Real)) {
  std::vector<LadderPoint> points;
  for (int k = 0; k < n; ++k) {
    const Real dt = std::ldexp(0.1, -k);
    points.push_back({dt, e(dt)});
  }
  return points;
}

TEST(OrderFit, RecoversAPurePowerLaw) {
  const OrderFit f = fit_order(ladder(6, [](Real h) { return 0.3 * h * h * h; }));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 3.0, 1e-12);
  EXPECT_EQ(f.why, "coarser than the 4 finest: 0,1");
}

TEST(OrderFit, LeavesOutErrorsWithin100TimesTheReferenceErrorAndSaysSo) {
  // e = 100 h^4 from 1e-2 down to 5.96e-10 and 3.73e-11 at the two finest
  // dt; a reference whose error is 1e-11 vouches for errors above 1e-9
  // only: those two are out, for the reference.
  const auto points = ladder(8, [](Real h) { return 100 * std::pow(h, 4); });
  OrderFitRule rule;
  rule.reference_floor = 100 * 1e-11;
  const OrderFit f = fit_order(points, rule);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 4.0, 1e-9);
  EXPECT_NE(f.why.find("within 100x the reference's error: 6,7"), std::string::npos) << f.why;
  EXPECT_EQ(f.count(LeftOut::reference), 2u);
  EXPECT_FALSE(f.used.back());
}

TEST(OrderFit, LeavesOutWhatTheCallerFoundAtTheIntegratorsRoundingBeforeTheReference) {
  // The two finest points are rounding-limited (and below the reference's
  // floor too): they are the integrator's rounding, not the reference's.
  auto points = ladder(8, [](Real h) { return 100 * std::pow(h, 4); });
  points[6].rounding = points[7].rounding = true;
  OrderFitRule rule;
  rule.reference_floor = 2 * points[6].error;
  const OrderFit f = fit_order(points, rule);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 4.0, 1e-9);
  EXPECT_EQ(f.count(LeftOut::rounding), 2u);
  EXPECT_EQ(f.count(LeftOut::reference), 0u);
  EXPECT_NE(f.why.find("at the integrator's rounding: 6,7"), std::string::npos) << f.why;
}

TEST(OrderFit, LeavesOutPreAsymptoticAndDivergedPoints) {
  const std::vector<Real> e = {NAN, 0.2, 0.04, 0.01, 0.0025, 0.000625, 0.00015625};
  std::vector<LadderPoint> points;
  for (std::size_t k = 0; k < e.size(); ++k) points.push_back({std::ldexp(0.1, -static_cast<int>(k)), e[k], k != 0});
  const OrderFit f = fit_order(points);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 2.0, 1e-9);
  EXPECT_NE(f.why.find("diverged: 0"), std::string::npos) << f.why;
  EXPECT_NE(f.why.find("pre-asymptotic: 1"), std::string::npos) << f.why;
}

TEST(OrderFit, ReportsWhenNoRangeRemains) {
  const OrderFit f = fit_order({{0.1, 1.0}, {0.05, 0.5}});
  EXPECT_FALSE(f.ok);
  EXPECT_TRUE(std::isnan(f.order));
}

TEST(RoundingLevel, IsTheRandomWalkOfNRoundings) {
  // eps sqrt(n) |x| / L: 1e4 steps at coordinates of 10 scales.
  EXPECT_DOUBLE_EQ(rounding_level(10000, 10), std::numeric_limits<Real>::epsilon() * 100 * 10);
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

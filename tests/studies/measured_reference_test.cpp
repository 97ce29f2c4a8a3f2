// The studies judge every error against a reference whose own error is
// measured: the drift study's position errors without a closed form, the
// fits' adequacy with a deliberately weak reference, the integrator's own
// rounding found by a rerun in long double, and cache keys that tell the
// precisions apart.
#include <odeval/problems/catalog.hpp>
#include <odeval/references/reference_key.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace odeval {

using execution::all_builtin_integrators;
using execution::builtin_integrator;
using execution::IntegratorChoice;
using output::column;
using output::Table;
using references::BuildIdentity;
using references::output_times;
using references::reference_key_text;
using references::ReferenceRequest;
using runs::ConvergenceCase;
using runs::ConvergencePoint;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::DriftResult;
using runs::DriftSettings;
using runs::LeftOut;
using runs::run_convergence;
using runs::run_drift;
namespace {

std::vector<IntegratorChoice> choose(std::initializer_list<const char*> names) {
  std::vector<IntegratorChoice> out;
  for (const char* n : names) out.push_back(builtin_integrator(n));
  return out;
}

// The eccentric orbit with its closed form taken away: its reference is then
// rkf78-long-double, whose error over the drift span (300 periods) is
// measured at 1e-10 of L. The position errors it gives must be those the
// closed form gives, within 1%: forest-ruth 2.84e-7 and rk4 1.11e-7 at
// dt = 0.001 (against 1.49e-5 and 1.51e-5 once, with a reference solved at
// 1e-10 and no measure of its error).
TEST(DriftReference, WithoutItsClosedFormTheOrbitsPositionErrorsAreTheClosedFormsWithin1Percent) {
  const Problem with = make_problem("kepler-eccentric");
  Problem without = with;
  without.exact = {};
  without.closed_form.reset();
  const auto check = [&](const std::vector<IntegratorChoice>& integrators, const std::vector<Real>& dts) {
    DriftSettings s;
    s.dts = dts;
    const DriftResult a = run_drift({with}, integrators, s, {});
    const DriftResult b = run_drift({without}, integrators, s, {});
    ASSERT_EQ(a.cases.size(), b.cases.size());
    int compared = 0;
    for (std::size_t k = 0; k < a.cases.size(); ++k) {
      SCOPED_TRACE(a.cases[k].integrator + " at dt = " + std::to_string(a.cases[k].dt));
      EXPECT_EQ(a.references.front().name, "closed-form");
      EXPECT_EQ(b.references.front().name, "rkf78-long-double");
      if (a.cases[k].diverged) {
        EXPECT_TRUE(b.cases[k].diverged);
        continue;
      }
      EXPECT_NEAR(b.cases[k].max_position_error, a.cases[k].max_position_error, 0.01 * a.cases[k].max_position_error);
      EXPECT_TRUE(std::isfinite(b.cases[k].reference_error));
      EXPECT_FALSE(b.cases[k].position_error_unresolved);
      ++compared;
    }
    EXPECT_GT(compared, 0);
  };
  check(choose({"forest-ruth", "rk4"}), {0.001, 0.002});
  check(all_builtin_integrators(), {});  // every integrator at the problem's drift dt
}

// rk4 on the spring judged against gsl-rkf45 at 1e-6: that reference's
// measured error (against rkf78-long-double) is about 1e-6, so the errors
// below 1e-4 are its, and the fit says so.
TEST(ConvergenceAdequacy, AWeakReferenceIsInadequate) {
  ConvergenceSettings s;
  s.reference = "gsl-rkf45";
  s.reference_tolerance = 1e-6;
  const ConvergenceResult r = run_convergence({make_problem("spring")}, choose({"rk4"}), s, {});
  ASSERT_EQ(r.cases.size(), 1u);
  const ConvergenceCase& c = r.cases.front();
  EXPECT_EQ(c.reference, r.references.front());  // one reference, held once
  ASSERT_TRUE(c.reference->error.measured()) << c.reference->error.method;
  EXPECT_GT(c.reference->error.position, 1e-8);
  EXPECT_EQ(c.reference->error.method, "against rkf78-long-double at 1e-16");
  EXPECT_GT(c.fit_position.count(LeftOut::reference), 0u);
  const Table fits = r.fits_table();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(fits.columns.begin(), fits.columns.end(), name) - fits.columns.begin());
  };
  const std::string adequacy = std::get<std::string>(fits.rows.front().at(column("adequacy")));
  EXPECT_EQ(adequacy.rfind("INADEQUATE", 0), 0u) << adequacy;
  const std::string left_out = std::get<std::string>(fits.rows.front().at(column("left_out")));
  EXPECT_NE(left_out.find("within 100x the reference's error"), std::string::npos) << left_out;
}

// rk4 on the spring down to dt = T / 2^17: the finest errors are double's
// rounding (a random walk of 1e5 roundings of 10.5 eps), which the same runs
// in long double do not have. The fit leaves them out as the integrator's
// rounding, not the reference's, and fits 4 from the others.
TEST(ConvergenceRounding, ALongDoubleRerunFindsTheIntegratorsOwnRounding) {
  const Problem p = make_problem("spring");
  ConvergenceSettings s;
  s.dt_max = p.run.dt_max;
  s.levels = 12;
  const ConvergenceResult r = run_convergence({p}, choose({"rk4"}), s, {});
  const ConvergenceCase& c = r.cases.front();
  ASSERT_TRUE(c.fit_position.ok);
  EXPECT_NEAR(c.fit_position.order, 4, 0.1);
  EXPECT_GT(c.fit_position.count(LeftOut::rounding), 0u);
  const ConvergencePoint& finest = c.points.back();
  EXPECT_TRUE(finest.rounding_position);
  // The first rounding-limited point was rerun: its long double error is
  // well below the double one (rounding is most of the latter).
  for (const ConvergencePoint& pt : c.points) {
    if (!pt.rounding_position) continue;
    ASSERT_TRUE(std::isfinite(pt.error_position_long_double));
    EXPECT_LT(pt.error_position_long_double, 0.9 * pt.error_position);
    break;
  }
}

TEST(ReferenceKey, TellsThePrecisionsAndTheMeasurementApart) {
  const Problem p = make_problem("figure-eight");
  const std::vector<Real> times = output_times(p.t0, p.t0 + p.run.t_end, p.run.output_interval);
  const BuildIdentity build{"v1", "", "libraries", "compiler"};
  const auto key = [&](const ReferenceRequest& r) { return reference_key_text(p, times, r, build).value(); };
  const std::string extended = key({.name = "rkf78-long-double"});
  const std::string rk8pd = key({.name = "gsl-rk8pd"});
  EXPECT_NE(extended.find("precision: long double\n"), std::string::npos);
  EXPECT_NE(rk8pd.find("precision: double\n"), std::string::npos);
  EXPECT_NE(key({.name = "gsl-rk8pd", .measure_error = true}), rk8pd);
  EXPECT_NE(key({.name = "gsl-rk8pd", .measure_error = true}).find("error measured: against rkf78-long-double"),
            std::string::npos);
}

}  // namespace
}  // namespace odeval

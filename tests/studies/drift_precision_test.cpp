// The drift study in float (docs/precision.md, docs/drift.md): a float case
// steps in float against the same double references, its class and trend
// judged at float's rounding level 3 u sqrt(n) G, and it leaves the double
// cases' rows as they are.
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/drift.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using runs::DriftCase;
using runs::DriftClass;
using runs::DriftResult;
using runs::DriftSettings;
using runs::Precision;
using runs::run_drift;

namespace {

// A cell as text, a number by its bits (so that NaN, which the drift tables
// hold where a drift is not measured, equals itself).
std::string bits_of(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return std::to_string(std::bit_cast<std::uint64_t>(*d));
  if (const auto* s = std::get_if<std::string>(&c)) return "s:" + *s;
  if (const auto* i = std::get_if<std::int64_t>(&c)) return "i:" + std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&c)) return *b ? "true" : "false";
  return "empty";
}

// The rows of `precision` ("double", "float"), wall times and case indices
// aside: what must not depend on which other cases ran.
std::vector<std::vector<std::string>> rows_of(const Table& t, const std::string& precision) {
  const std::size_t p = column(t, "precision");
  const auto wall = std::find(t.columns.begin(), t.columns.end(), "wall_seconds");
  std::vector<std::vector<std::string>> out;
  for (const auto& row : t.rows) {
    if (std::get<std::string>(row[p]) != precision) continue;
    std::vector<std::string> text;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const bool timed = wall != t.columns.end() && k == static_cast<std::size_t>(wall - t.columns.begin());
      text.push_back(timed ? "timed" : bits_of(row[k]));
    }
    out.push_back(text);
  }
  return out;
}

const DriftCase& case_of(const DriftResult& r, const std::string& integrator, Precision precision) {
  for (const auto& c : r.cases) {
    if (c.integrator == integrator && c.precision == precision) return c;
  }
  throw std::logic_error("no case " + integrator);
}

DriftSettings in(std::vector<Precision> precisions) {
  DriftSettings s;
  s.precisions = std::move(precisions);
  return s;
}

std::vector<IntegratorChoice> choices(std::initializer_list<const char*> names) {
  std::vector<IntegratorChoice> out;
  for (const char* n : names) out.push_back(builtin_integrator(n));
  return out;
}

// `spring`'s parameters (spring_on_anchor: k = m = 1, rest 10, xi0 = 0.3,
// v0 = 0.4, amplitude 0.5, E_s = k A^2), written here, not read from the
// problem.
constexpr double kRest = 10, kXi0 = 0.3, kV0 = 0.4, kEnergyScale = 0.25;
constexpr double kU = 0x1p-24;  // float's unit roundoff

// The largest (|x f| + m v^2) / E_s on symplectic Euler's orbit: its map
// (v += h a; x += h v) keeps xi^2 + v^2 - h xi v exactly, an ellipse that
// departs from the circle of radius 0.5 by O(h).
double symplectic_euler_orbit_sensitivity(double h) {
  const double invariant = kXi0 * kXi0 + kV0 * kV0 - h * kXi0 * kV0;
  double g = 0;
  for (int k = -200000; k <= 200000; ++k) {
    const double xi = 0.6 * k / 200000;
    const double disc = h * h * xi * xi - 4 * (xi * xi - invariant);
    if (disc < 0) continue;
    for (double sign : {-1.0, 1.0}) {
      const double v = (h * xi + sign * std::sqrt(disc)) / 2;
      g = std::max(g, (std::abs((kRest + xi) * xi) + v * v) / kEnergyScale);
    }
  }
  return g;
}

}  // namespace

TEST(DriftPrecision, FloatRunsAreTheSameBitsTwiceAndNotTheDoubleRuns) {
  const Problem p = make_problem("spring");
  DriftSettings s = in({Precision::double_precision, Precision::float_precision});
  s.periods = 30;
  const auto integrators = choices({"symplectic-euler", "rk4"});
  const DriftResult a = run_drift({p}, integrators, s, RunControl{1});
  const DriftResult b = run_drift({p}, integrators, s, RunControl{2});
  ASSERT_EQ(a.cases.size(), 4u);
  for (const char* name : {"symplectic-euler", "rk4"}) {
    const DriftCase& fa = case_of(a, name, Precision::float_precision);
    const DriftCase& fb = case_of(b, name, Precision::float_precision);
    const DriftCase& d = case_of(a, name, Precision::double_precision);
    ASSERT_EQ(fa.samples.size(), fb.samples.size());
    ASSERT_EQ(fa.samples.size(), d.samples.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < fa.samples.size(); ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fa.samples[k].energy_error),
                std::bit_cast<std::uint64_t>(fb.samples[k].energy_error))
          << name << " sample " << k;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fa.samples[k].position_error),
                std::bit_cast<std::uint64_t>(fb.samples[k].position_error))
          << name << " sample " << k;
      if (fa.samples[k].energy_error != d.samples[k].energy_error) ++differ;
    }
    EXPECT_GT(differ, fa.samples.size() / 2) << name << ": the float case must have stepped in float";
    EXPECT_EQ(std::bit_cast<std::uint64_t>(fa.rounding_level), std::bit_cast<std::uint64_t>(fb.rounding_level));
  }
  EXPECT_EQ(rows_of(a.summary_table(), "float"), rows_of(b.summary_table(), "float"));
  EXPECT_EQ(rows_of(a.series_table(), "float"), rows_of(b.series_table(), "float"));
}

TEST(DriftPrecision, FloatSymplecticEulerOnTheSpringIsBoundedAndJudgedAtFloatsLevel) {
  const Problem p = make_problem("spring");
  const DriftResult r = run_drift({p}, choices({"symplectic-euler"}), in({Precision::float_precision}), RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const DriftCase& c = r.cases[0];
  ASSERT_EQ(c.precision, Precision::float_precision);
  ASSERT_FALSE(c.diverged);
  // 300 periods of 2 pi at dt = 0.1.
  const auto n = static_cast<std::int64_t>(std::llround(300 * 2 * std::numbers::pi / 0.1));
  EXPECT_NEAR(static_cast<double>(c.steps), static_cast<double>(n), 1);
  // G over the samples: the orbit's largest, reached at the turning points
  // xi = +-0.49 (the samples' phases come within a percent of them).
  const double g = symplectic_euler_orbit_sensitivity(c.dt);
  EXPECT_LE(c.rounding_sensitivity, g * (1 + 1e-3));
  EXPECT_GE(c.rounding_sensitivity, g * 0.99);
  const double level = 3 * kU * std::sqrt(static_cast<double>(c.steps)) * c.rounding_sensitivity;
  EXPECT_DOUBLE_EQ(c.rounding_level, level);
  EXPECT_GT(c.rounding_level, 3 * kU * std::sqrt(static_cast<double>(n)) * g * 0.99);
  EXPECT_LT(c.rounding_level, 3 * kU * std::sqrt(static_cast<double>(n)) * g * 1.001);
  // The truncation's bounded oscillation, (h / 2) |xi v| / E_s up to
  // 0.05, is far above the level: the class is its law's, bounded.
  EXPECT_GT(c.max_energy_error, 10 * c.rounding_level);
  EXPECT_EQ(c.fit.kind, DriftClass::bounded);
  EXPECT_LT(c.fit.exponent, 0.3);
}

TEST(DriftPrecision, FloatRk4sLossOnTheSpringIsBelowFloatsLevel) {
  // rk4's energy factor per step is 1 - h^6 / 72 (w = 1): over n = 18850
  // steps at h = 0.1 a loss of n h^6 / 72 E0 = 1.3e-4 E_s (E0 = E_s / 2),
  // secular in double; in float the level 3 u sqrt(n) G is 5e-4 E_s and the
  // walk's standard deviation at most a fifth of it: the loss is not
  // resolved, the run is bounded at rounding.
  const Problem p = make_problem("spring");
  const DriftResult r =
      run_drift({p}, choices({"rk4"}), in({Precision::double_precision, Precision::float_precision}), RunControl{1});
  const DriftCase& d = case_of(r, "rk4", Precision::double_precision);
  const DriftCase& f = case_of(r, "rk4", Precision::float_precision);
  EXPECT_EQ(d.fit.kind, DriftClass::secular);
  EXPECT_EQ(d.rounding_level, runs::kDoubleRoundingLevel);
  const double loss = static_cast<double>(f.steps) * std::pow(f.dt, 6) / 72 / 2;
  EXPECT_NEAR(d.max_energy_error, loss, 0.05 * loss);
  EXPECT_GT(f.rounding_level, 2 * loss);
  EXPECT_LT(f.max_energy_error, f.rounding_level);
  EXPECT_EQ(f.fit.kind, DriftClass::bounded);
  const Table t = r.summary_table();
  const std::size_t trend = column(t, "energy_trend"), precision = column(t, "precision");
  for (const auto& row : t.rows) {
    const bool is_float = std::get<std::string>(row[precision]) == "float";
    EXPECT_EQ(std::get<std::string>(row[trend]), is_float ? "rounding" : "loss");
  }
}

TEST(DriftPrecision, DoubleRowsAreTheSameWithFloatCasesBesideThem) {
  const std::vector<Problem> problems{make_problem("spring"), make_problem("kepler-eccentric")};
  const auto integrators = choices({"symplectic-euler", "velocity-verlet"});
  DriftSettings alone;
  alone.periods = 20;
  DriftSettings both = alone;
  both.precisions = {Precision::double_precision, Precision::float_precision};
  const DriftResult a = run_drift(problems, integrators, alone, RunControl{2});
  const DriftResult b = run_drift(problems, integrators, both, RunControl{2});
  ASSERT_EQ(b.cases.size(), 2 * a.cases.size());
  for (const auto& table : {&DriftResult::summary_table, &DriftResult::series_table}) {
    const Table ta = (a.*table)(), tb = (b.*table)();
    EXPECT_EQ(column(ta, "precision"), column(ta, "integrator") + 1);
    EXPECT_EQ(rows_of(ta, "double"), rows_of(tb, "double")) << ta.name;
    EXPECT_EQ(rows_of(ta, "double").size(), rows_of(tb, "float").size()) << ta.name;
  }
  // The float note is added after the double table's own.
  const Table sa = a.summary_table(), sb = b.summary_table();
  ASSERT_EQ(sb.notes.size(), sa.notes.size() + 1);
  EXPECT_EQ(sa.notes, std::vector<std::string>(sb.notes.begin(), sb.notes.end() - 1));
  EXPECT_EQ(a.series_table().notes, b.series_table().notes);
  // Case indices: (precision * problems + problem) * integrators + integrator:
  // a double case keeps its double-only index.
  for (const auto& c : b.cases) {
    const std::int64_t problem = c.problem == "spring" ? 0 : 1;
    const std::int64_t integrator = c.integrator == "symplectic-euler" ? 0 : 1;
    const std::int64_t precision = c.precision == Precision::float_precision ? 1 : 0;
    EXPECT_EQ(c.case_index, (precision * 2 + problem) * 2 + integrator) << c.problem << " " << c.integrator;
  }
}

TEST(DriftPrecision, AnIntegratorWithoutAFloatFormIsRefusedBeforeAnythingRuns) {
  const Problem p = make_problem("spring");
  try {
    (void)run_drift({p}, choices({"rk4", "implicit-euler"}), in({Precision::float_precision}), RunControl{1});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--precision: no float form of implicit-euler"), std::string::npos)
        << e.what();
  }
}

TEST(DriftPrecision, TheLevelFollowsThePrecision) {
  EXPECT_EQ(runs::drift_rounding_level(Precision::double_precision, 18850, 21), runs::kDoubleRoundingLevel);
  EXPECT_DOUBLE_EQ(runs::drift_rounding_level(Precision::float_precision, 10000, 2), 3 * kU * 100 * 2);
  // Never below the double level: the energies are evaluated in double.
  EXPECT_EQ(runs::drift_rounding_level(Precision::float_precision, 4, 1e-6), runs::kDoubleRoundingLevel);
}

}  // namespace odeval

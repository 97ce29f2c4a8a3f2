// The stability and work-precision studies in float (docs/stability.md,
// docs/precision.md): a float case's runs step in float and are judged in
// double by the same bound, each (problem, integrator, precision) its own
// case, and asking for float leaves the double rows as they are.
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/stability.hpp>
#include <odeval/runs/workprecision.hpp>

#include <gtest/gtest.h>

#include "support/precision_rows.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

using testing::rows_of;

using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::Precision;
using runs::run_convergence;
using runs::run_stability;
using runs::run_workprecision;
using runs::StabilityCase;
using runs::StabilityResult;
using runs::StabilitySettings;
using runs::WorkPrecisionSettings;

namespace {

constexpr Precision kDouble = Precision::double_precision;
constexpr Precision kFloat = Precision::float_precision;

// `spring`'s parameters (spring_on_anchor: k = m = 1, xi0 = 0.3, v0 = 0.4,
// L = V = 0.5), written here, not read from the problem; the study's bound
// is 10 scales.
constexpr double kK = 1, kM = 1, kXi0 = 0.3, kV0 = 0.4, kL = 0.5, kBound = 10;

// The largest h at which symplectic Euler (v' = v - h w^2 xi, xi' = xi + h v')
// keeps `spring` within the bound. Its map conserves I = v^2 + w^2 xi^2 -
// h w^2 xi v, an ellipse whose largest |xi| is sqrt(I / (w^2 (1 - h^2 w^2 /
// 4))) (and largest |v| w times that): as h w -> 2 it stretches without
// bound. The orbit turns by nearly pi a step and so reaches the ellipse's end
// within the span, where the excursion |xi - xi0| / L is (max |xi| + xi0) / L
// (which binds before |v| / V). So the limit lies a little below 2 / w (by
// 2.3e-4 of it): the h where that excursion reaches the bound, bisected here.
double symplectic_euler_bounded_limit() {
  const double w = std::sqrt(kK / kM);
  const auto excursion = [&](double h) {
    const double invariant = kV0 * kV0 + w * w * kXi0 * kXi0 - h * w * w * kXi0 * kV0;
    const double max_xi = std::sqrt(invariant / (w * w * (1 - h * h * w * w / 4)));
    return (max_xi + kXi0) / kL;
  };
  double lo = 1 / w, hi = 2 / w;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    (excursion(mid) <= kBound ? lo : hi) = mid;
  }
  return lo;
}

const StabilityCase& case_of(const StabilityResult& r, const std::string& integrator, Precision precision) {
  for (const auto& c : r.cases) {
    if (c.integrator == integrator && c.precision == precision) return c;
  }
  throw std::logic_error("no case " + integrator);
}

StabilitySettings with(std::vector<Precision> precisions) {
  StabilitySettings s;
  s.precisions = std::move(precisions);
  return s;
}

}  // namespace

TEST(StabilityPrecision, FloatSymplecticEulerOnSpringAtTheLimitOfTheory) {
  const StabilitySettings s = with({kFloat});
  const StabilityResult r =
      run_stability({make_problem("spring")}, {builtin_integrator("symplectic-euler")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1U);
  const StabilityCase& c = r.cases[0];
  EXPECT_EQ(c.precision, kFloat);
  ASSERT_TRUE(c.largest_stable_dt);
  const double w = std::sqrt(kK / kM);
  // The linear theory (2 / w) to the bisection's tolerance ...
  EXPECT_LE(std::abs(*c.largest_stable_dt / (2 / w) - 1), s.relative_tolerance) << *c.largest_stable_dt;
  // ... and, closer, the bound's limit: the bisection returns the stable end
  // of a bracket narrower than its tolerance. Float's rounding of the map's
  // coefficients (~1e-7) moves it by far less than that.
  const double bounded = symplectic_euler_bounded_limit();
  EXPECT_LE(*c.largest_stable_dt, bounded * (1 + 1e-5));
  EXPECT_GE(*c.largest_stable_dt, bounded / (1 + s.relative_tolerance));
  // The theory columns are the method's, not the precision's.
  ASSERT_TRUE(c.theoretical_dt);
  EXPECT_DOUBLE_EQ(*c.theoretical_dt, 2 / w);
}

TEST(StabilityPrecision, FloatCasesRunTheFloatForm) {
  // symplectic-euler whose float form counts its integrators: every run of a
  // float case makes one, a double case none.
  auto made = std::make_shared<int>(0);
  IntegratorChoice counted = builtin_integrator("symplectic-euler");
  counted.make_float = [made, inner = counted.make_float] {
    ++*made;
    return inner();
  };
  const auto double_only = run_stability({make_problem("spring")}, {counted}, with({kDouble}), RunControl{1});
  EXPECT_EQ(*made, 0);
  const auto float_only = run_stability({make_problem("spring")}, {counted}, with({kFloat}), RunControl{1});
  ASSERT_EQ(float_only.cases.size(), 1U);
  EXPECT_EQ(*made, float_only.cases[0].runs);
  EXPECT_GT(*made, 0);
}

TEST(StabilityPrecision, BothLeavesTheDoubleRowsAndIsDeterministic) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("spring-damped-under")};
  const std::vector<IntegratorChoice> integrators = {builtin_integrator("symplectic-euler"), builtin_integrator("rk4")};
  const StabilityResult alone = run_stability(problems, integrators, with({kDouble}), RunControl{1});
  const StabilityResult both = run_stability(problems, integrators, with({kDouble, kFloat}), RunControl{2});
  const StabilityResult again = run_stability(problems, integrators, with({kDouble, kFloat}), RunControl{1});
  const StabilityResult float_alone = run_stability(problems, integrators, with({kFloat}), RunControl{1});
  const Table ta = alone.table(), tb = both.table(), tg = again.table(), tf = float_alone.table();
  EXPECT_EQ(rows_of(tb, "double"), rows_of(ta, "double"));
  EXPECT_EQ(rows_of(tb, "double").size(), 4U);
  EXPECT_EQ(rows_of(ta, "float").size(), 0U);
  // Float rows: the same from run to run, with other jobs, and alone.
  EXPECT_EQ(rows_of(tb, "float").size(), 4U);
  EXPECT_EQ(tb.rows, tg.rows);
  EXPECT_EQ(rows_of(tb, "float"), rows_of(tf, "float"));
  // Each (problem, integrator, precision) a case, numbered
  // (precision * problems + problem) * integrators + integrator: a double
  // case keeps its double-only number.
  for (const auto& c : both.cases) {
    const std::size_t i = c.problem == "spring" ? 0 : 1, j = c.integrator == "symplectic-euler" ? 0 : 1;
    const std::size_t k = c.precision == kDouble ? 0 : 1;
    EXPECT_EQ(c.case_index, static_cast<std::int64_t>((k * 2 + i) * 2 + j)) << c.problem << " " << c.integrator;
  }
  EXPECT_EQ(tb.case_index, tg.case_index);
  // The theory is the method's: the same in either precision.
  for (const auto& name : {"symplectic-euler", "rk4"}) {
    EXPECT_EQ(case_of(both, name, kDouble).theoretical_dt, case_of(both, name, kFloat).theoretical_dt);
  }
}

TEST(StabilityPrecision, FloatRefusesMethodsWithoutAFloatForm) {
  try {
    (void)run_stability({make_problem("spring")}, {builtin_integrator("rk4"), builtin_integrator("implicit-euler")},
                        with({kDouble, kFloat}), RunControl{1});
    FAIL() << "no refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--precision: no float form of implicit-euler"), std::string::npos)
        << e.what();
  }
}

TEST(WorkPrecisionPrecision, FloatRowsAreTheFloatConvergencePoints) {
  const std::vector<Problem> problems = {make_problem("spring")};
  ConvergenceSettings cs;
  cs.dt_max = problems[0].run.dt_max;
  cs.levels = 3;
  cs.precisions = {kDouble, kFloat};
  cs.float_levels_beyond = 0;  // the same three dt in both precisions: each float row has a double twin
  const ConvergenceResult conv =
      run_convergence(problems, {builtin_integrator("symplectic-euler"), builtin_integrator("rk4")}, cs, RunControl{1});
  WorkPrecisionSettings ws;
  ws.references = {"gsl-rk8pd"};
  ws.tolerances = {1e-6};
  const Table t = run_workprecision(problems, conv, ws, RunControl{1}).table;
  const std::size_t method = column(t, "method"), precision = column(t, "precision"), kind = column(t, "kind"),
                    dt = column(t, "dt"), error = column(t, "error_position"), work = column(t, "work");
  EXPECT_EQ(precision, method + 1);
  std::size_t floats = 0, references = 0;
  for (const auto& row : t.rows) {
    if (std::get<std::string>(row[kind]) == "reference") {
      ++references;
      EXPECT_EQ(std::get<std::string>(row[precision]), "double");
      continue;
    }
    const std::string p = std::get<std::string>(row[precision]);
    ASSERT_TRUE(p == "double" || p == "float") << p;
    if (p != "float") continue;
    ++floats;
    // The float point it comes from: its error, and the work of the double
    // point at the same dt (the same steps, the same evaluations).
    const auto& name = std::get<std::string>(row[method]);
    const Real h = std::get<Real>(row[dt]);
    bool found = false;
    for (const auto& c : conv.cases) {
      if (c.integrator != name) continue;
      for (const auto& pt : c.points) {
        if (pt.dt != h) continue;
        if (c.precision == kFloat) {
          found = true;
          EXPECT_EQ(std::get<Real>(row[error]), pt.error_position) << name << " dt " << h;
        }
      }
    }
    EXPECT_TRUE(found) << name << " dt " << h;
    const auto twin = std::find_if(t.rows.begin(), t.rows.end(), [&](const std::vector<Cell>& r) {
      return r[method] == row[method] && r[dt] == row[dt] && std::get<std::string>(r[precision]) == "double";
    });
    ASSERT_NE(twin, t.rows.end());
    EXPECT_EQ((*twin)[work], row[work]);
  }
  EXPECT_EQ(floats, 2U * 3U);  // two integrators, three dt
  EXPECT_EQ(references, 1U);
}

}  // namespace odeval

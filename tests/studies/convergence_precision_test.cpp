// The convergence study in float (docs/precision.md): a float case is its own
// fit against the same double reference, its rounding judged at float's
// level, and it leaves the double cases' rows as they are.
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/closed_form.hpp>
#include <odeval/runs/convergence.hpp>

#include <gtest/gtest.h>

#include "support/precision_rows.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

using testing::rows_of;

using execution::builtin_integrator;
using execution::RunControl;
using output::Cell;
using output::column;
using output::Table;
using runs::ConvergenceCase;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::Precision;
using runs::run_convergence;

namespace {

const ConvergenceCase& case_of(const ConvergenceResult& r, const std::string& integrator, Precision precision) {
  for (const auto& c : r.cases) {
    if (c.integrator == integrator && c.precision == precision) return c;
  }
  throw std::logic_error("no case " + integrator);
}

// `spring`'s parameters (spring_on_anchor: k = m = 1, xi0 = 0.3, v0 = 0.4,
// rest 10, L = 0.5), written here, not read from the problem.
constexpr double kXi0 = 0.3, kV0 = 0.4, kL = 0.5;

// Symplectic Euler's position error on the undamped oscillator (w = 1) from
// its map's closed form (docs/precision.md): cos th = 1 - h^2 / 2,
// xi_n = xi0 cos n th + (v0 - h xi0 / 2) / sqrt(1 - h^2 / 4) sin n th; the
// largest over the outputs j = 1..outputs, each `per_output` steps apart.
double symplectic_euler_error(double h, int per_output, int outputs) {
  const double th = std::acos(1 - h * h / 2);
  const double b = (kV0 - h * kXi0 / 2) / std::sqrt(1 - h * h / 4);
  double e = 0;
  for (int j = 1; j <= outputs; ++j) {
    const double n = static_cast<double>(j) * per_output;
    const double t = n * h;
    const double map = kXi0 * std::cos(n * th) + b * std::sin(n * th);
    e = std::max(e, std::abs(map - (kXi0 * std::cos(t) + kV0 * std::sin(t))) / kL);
  }
  return e;
}

// Both precisions on the ladder dt_max / 2^k, k < levels, float's not
// extended past it.
ConvergenceSettings both_on(Real dt_max, int levels) {
  ConvergenceSettings s;
  s.dt_max = dt_max;
  s.levels = levels;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  s.float_levels_beyond = 0;
  return s;
}

}  // namespace

TEST(ConvergencePrecision, FloatSymplecticEulerOnTheSpringIsItsMapsTruncationAtCoarseSteps) {
  const Problem p = make_problem("spring");
  const Real interval = p.run.output_interval;
  const int outputs = static_cast<int>(std::lround((p.run.t_end - p.t0) / interval));
  const ConvergenceResult r =
      run_convergence({p}, {builtin_integrator("symplectic-euler")}, both_on(interval / 8, 5), RunControl{1});
  ASSERT_TRUE(r.complete());
  const ConvergenceCase& d = case_of(r, "symplectic-euler", Precision::double_precision);
  const ConvergenceCase& f = case_of(r, "symplectic-euler", Precision::float_precision);
  ASSERT_EQ(f.points.size(), 5u);
  // Float rounds x at 10.3 on a grid of ulp = 2^-20: one rounding a step, a
  // random walk of standard deviation ulp sqrt(n / 24) / L in the position
  // after n steps, and the initial state's rounding (at most ulp / 2). Ten
  // standard deviations and one ulp bound the float error's departure from
  // the truncation error, which is 20 to 300 times larger on this ladder.
  const double ulp = std::ldexp(1.0, -20);
  for (std::size_t k = 0; k < f.points.size(); ++k) {
    const auto& pt = f.points[k];
    const int per_output = static_cast<int>(std::lround(interval / pt.dt));
    const double truncation = symplectic_euler_error(pt.dt, per_output, outputs);
    const double bound = 10 * ulp * std::sqrt(static_cast<double>(pt.steps) / 24) / kL + ulp / kL;
    EXPECT_NEAR(pt.error_position, truncation, bound) << "float, dt " << pt.dt;
    EXPECT_NEAR(d.points[k].error_position, truncation, 1e-9) << "double, dt " << pt.dt;
    EXPECT_NE(pt.error_position, d.points[k].error_position) << "the float case must have stepped in float";
    EXPECT_FALSE(pt.rounding_position) << "truncation dominates at dt " << pt.dt;
  }
  ASSERT_TRUE(f.fit_position.ok) << f.fit_position.why;
  ASSERT_TRUE(d.fit_position.ok) << d.fit_position.why;
  EXPECT_NEAR(f.fit_position.order, 1, 0.1);
  EXPECT_NEAR(f.fit_position.order, d.fit_position.order, 0.01);
}

TEST(ConvergencePrecision, FloatPointsAtFloatsRoundingAreLeftOutNotFittedAsAWrongOrder) {
  // Velocity Verlet on the spring's default ladder: at its finest dt
  // (1.68e-3) the truncation error 0.28 h^2 = 7.9e-7 is far below float's
  // rounding walk (about 3.6e-5 L after 5120 steps, docs/precision.md), so
  // the float error there is rounding, and off the double run's by far more
  // than a tenth.
  const Problem p = make_problem("spring");
  ConvergenceSettings s;
  s.precisions = {Precision::float_precision};
  s.float_levels_beyond = 0;
  const ConvergenceResult r = run_convergence({p}, {builtin_integrator("velocity-verlet")}, s, RunControl{1});
  ASSERT_TRUE(r.complete());
  const ConvergenceCase& f = r.cases.at(0);
  ASSERT_EQ(f.precision, Precision::float_precision);
  const auto& finest = f.points.back();
  ASSERT_LT(finest.dt, 2e-3);
  EXPECT_TRUE(finest.rounding_position);
  EXPECT_FALSE(f.fit_position.used.back());
  EXPECT_GT(finest.error_position, 10 * 0.28 * finest.dt * finest.dt);
  ASSERT_TRUE(f.fit_position.ok) << f.fit_position.why;
  EXPECT_NEAR(f.fit_position.order, 2, 0.3) << f.fit_position.why;
}

// Where float's error turns upward, the fits table says so, with the floor
// and its dt. Velocity Verlet on the spring: docs/precision.md's theory (the
// truncation 0.280 h^2 against the rounding walk R sqrt(T / h), R = 4.98e-7,
// T = 8.608) puts the smallest error E* = 2.75e-5 at h* = 4.43e-3; the
// ladder's points are a factor 2 apart and one run's walk scatters by a
// factor 3 or so about its median. In double the error falls to the finest dt.
TEST(ConvergencePrecision, TheFitsTableGivesFloatsFloorAndTheDtOfSmallestError) {
  const Problem p = make_problem("spring");
  ConvergenceSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  const ConvergenceResult r = run_convergence({p}, {builtin_integrator("velocity-verlet")}, s, RunControl{1});
  ASSERT_TRUE(r.complete());
  const Table t = r.fits_table();
  ASSERT_EQ(t.rows.size(), 2u);
  const std::size_t precision = column(t, "precision"), error = column(t, "smallest_error"),
                    dt = column(t, "dt_of_smallest_error"), turns = column(t, "error_turns_up");
  for (const auto& row : t.rows) {
    const bool in_float = std::get<std::string>(row[precision]) == "float";
    SCOPED_TRACE(in_float ? "float" : "double");
    const ConvergenceCase& c =
        case_of(r, "velocity-verlet", in_float ? Precision::float_precision : Precision::double_precision);
    if (in_float) {
      EXPECT_TRUE(std::get<bool>(row[turns]));
      EXPECT_GT(std::get<Real>(row[dt]), c.points.back().dt);
      EXPECT_GT(std::get<Real>(row[dt]), 4.43e-3 / 2.5);
      EXPECT_LT(std::get<Real>(row[dt]), 4.43e-3 * 2.5);
      EXPECT_GT(std::get<Real>(row[error]), 2.75e-5 / 3);
      EXPECT_LT(std::get<Real>(row[error]), 2.75e-5 * 3);
    } else {
      EXPECT_FALSE(std::get<bool>(row[turns]));
      EXPECT_EQ(std::get<Real>(row[dt]), c.points.back().dt);
      EXPECT_EQ(std::get<Real>(row[error]), c.points.back().error_position);
    }
  }
}

TEST(ConvergencePrecision, FloatRunsAreTheSameBitsRunAfterRun) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("kepler-eccentric")};
  const std::vector<execution::IntegratorChoice> integrators = {builtin_integrator("symplectic-euler"),
                                                                builtin_integrator("rk4")};
  ConvergenceSettings s;
  s.precisions = {Precision::float_precision};
  const ConvergenceResult one = run_convergence(problems, integrators, s, RunControl{1});
  const ConvergenceResult two = run_convergence(problems, integrators, s, RunControl{2});
  ASSERT_EQ(one.cases.size(), two.cases.size());
  for (std::size_t c = 0; c < one.cases.size(); ++c) {
    ASSERT_EQ(one.cases[c].points.size(), two.cases[c].points.size());
    for (std::size_t k = 0; k < one.cases[c].points.size(); ++k) {
      const auto &a = one.cases[c].points[k], &b = two.cases[c].points[k];
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.error_position), std::bit_cast<std::uint64_t>(b.error_position));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.error_velocity), std::bit_cast<std::uint64_t>(b.error_velocity));
    }
  }
  EXPECT_EQ(rows_of(one.fits_table(), "float"), rows_of(two.fits_table(), "float"));
}

TEST(ConvergencePrecision, DoubleRowsDoNotDependOnWhetherFloatAlsoRan) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("kepler-eccentric")};
  const std::vector<execution::IntegratorChoice> integrators = {builtin_integrator("velocity-verlet"),
                                                                builtin_integrator("rk4")};
  const ConvergenceResult alone = run_convergence(problems, integrators, {}, RunControl{2});
  ConvergenceSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  const ConvergenceResult both = run_convergence(problems, integrators, s, RunControl{2});
  ASSERT_EQ(both.cases.size(), 2 * alone.cases.size());
  EXPECT_EQ(rows_of(alone.points_table(), "double"), rows_of(both.points_table(), "double"));
  EXPECT_EQ(rows_of(alone.fits_table(), "double"), rows_of(both.fits_table(), "double"));
  EXPECT_FALSE(rows_of(both.points_table(), "float").empty());
  // The double cases keep the indices of the run without float, the float
  // cases follow them.
  for (std::size_t c = 0; c < alone.cases.size(); ++c) {
    EXPECT_EQ(alone.cases[c].case_index, std::int64_t(c));
    EXPECT_EQ(both.cases[c].case_index, std::int64_t(c));
    EXPECT_EQ(both.cases[c].precision, Precision::double_precision);
    EXPECT_EQ(both.cases[alone.cases.size() + c].precision, Precision::float_precision);
  }
  const Table one = alone.points_table(), two = both.points_table();
  ASSERT_GT(two.case_index.size(), one.case_index.size());
  EXPECT_EQ(one.case_index,
            std::vector<std::int64_t>(two.case_index.begin(),
                                      two.case_index.begin() + static_cast<std::ptrdiff_t>(one.case_index.size())));
}

// Only the cases the subset names run in float; the double cases all run.
TEST(ConvergencePrecision, AFloatSubsetRunsOnlyTheCasesItNames) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("free-fall")};
  ConvergenceSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  s.float_subset = {.problems = {"spring"}, .integrators = {"rk4"}};
  // implicit-euler has no float form, but the subset does not ask it of it.
  const ConvergenceResult r =
      run_convergence(problems, {builtin_integrator("rk4"), builtin_integrator("implicit-euler")}, s, RunControl{2});
  ASSERT_EQ(r.cases.size(), 5u);
  std::size_t floats = 0;
  for (const auto& c : r.cases) {
    if (c.precision != Precision::float_precision) continue;
    ++floats;
    EXPECT_EQ(c.problem, "spring");
    EXPECT_EQ(c.integrator, "rk4");
    EXPECT_EQ(c.case_index, 4);  // (float * 2 problems + spring) * 2 integrators + rk4
  }
  EXPECT_EQ(floats, 1u);
}

// A float case's halving ladder goes on until its error turns upward, and
// stops there: velocity Verlet on the spring turns within the default
// ladder (docs/precision.md: h* = 4.4e-3), symplectic Euler below it
// (h* = 6e-4, the ladder ending at 1.68e-3). An explicit ladder is kept.
TEST(ConvergencePrecision, AFloatLadderGoesOnToWhereTheErrorTurnsUpward) {
  const Problem p = make_problem("spring");
  ConvergenceSettings s;
  s.precisions = {Precision::double_precision, Precision::float_precision};
  const ConvergenceResult r = run_convergence(
      {p}, {builtin_integrator("symplectic-euler"), builtin_integrator("velocity-verlet")}, s, RunControl{2});
  const std::size_t ladder = static_cast<std::size_t>(p.run.levels);
  for (const std::string name : {"symplectic-euler", "velocity-verlet"}) {
    SCOPED_TRACE(name);
    const ConvergenceCase& d = case_of(r, name, Precision::double_precision);
    const ConvergenceCase& f = case_of(r, name, Precision::float_precision);
    EXPECT_EQ(d.points.size(), ladder);
    ASSERT_GE(f.points.size(), ladder);
    ASSERT_LE(f.points.size(), ladder + static_cast<std::size_t>(s.float_levels_beyond));
    for (std::size_t k = 1; k < f.points.size(); ++k) EXPECT_EQ(f.points[k].dt, f.points[k - 1].dt / 2);
    // The last point is the first to measure more than a coarser one.
    double smallest = f.points.front().error_position;
    for (std::size_t k = 1; k + 1 < f.points.size(); ++k) {
      EXPECT_LE(f.points[k].error_position, smallest) << "turned up at dt " << f.points[k].dt << " and went on";
      smallest = std::min(smallest, f.points[k].error_position);
    }
    EXPECT_GT(f.points.back().error_position, smallest);
  }
  EXPECT_GT(case_of(r, "symplectic-euler", Precision::float_precision).points.size(), ladder);

  ConvergenceSettings listed;
  listed.precisions = {Precision::float_precision};
  listed.dts = {p.run.output_interval / 64, p.run.output_interval / 128};
  const ConvergenceResult e = run_convergence({p}, {builtin_integrator("symplectic-euler")}, listed, RunControl{1});
  EXPECT_EQ(e.cases.at(0).points.size(), 2u);
}

// Symplectic Euler's floor in float on the spring, against the theory of
// docs/precision.md, derived here from the oscillator's constants: the error
// C h (C from the map's closed form) plus the rounding of x, a random walk
// R sqrt(T / h) and, below h_c, a coherent drift K T h^-3/2 (its rms over
// the amplitude: a given amplitude's is a fixed function of it), the two in
// quadrature; E* is that model's minimum over h. The coherent term is a
// deterministic function of the amplitude, so one run samples it once: the
// floor is taken as the median over spring variants whose initial velocity
// spreads over 2% (which leaves C, a function of xi0 alone, unchanged), as
// the page's independent simulation does (its median floor 0.57 E*).
TEST(ConvergencePrecision, FloatSymplecticEulersFloorOnTheSpringIsTheTheorysWithinAFactor3) {
  const double ulp = std::ldexp(1.0, -20);  // floats in [8, 16): x = 10 + xi, |xi| <= 0.5
  const double T = 8.608, A = 0.5, w = 1;
  const double C = symplectic_euler_error(1e-4, 8608, 10) / 1e-4;  // the largest over the 10 outputs
  const double kappa = 1.28;  // a walk's maximum over the 11 outputs, in standard deviations (Monte Carlo)
  const double R = kappa * ulp / (kL * std::sqrt(24.0));
  const double K = 0.4935 * w * std::pow(ulp / (w * A), 1.5) * (A / kL) / (2 * std::acos(-1.0));
  double e_star = 1e9;
  for (double h = 1e-5; h < 1e-2; h *= 1.01) {
    const double walk = R * std::sqrt(T / h), coherent = K * T * std::pow(h, -1.5);
    e_star = std::min(e_star, C * h + std::hypot(walk, coherent));
  }
  ASSERT_GT(e_star, 2e-4);  // the model's minimum (docs/precision.md: 3.14e-4)
  ASSERT_LT(e_star, 5e-4);

  const Problem spring = make_problem("spring");
  std::vector<Problem> members;
  for (int j = 0; j < 32; j += 4) {
    const double v0 = kV0 * (1 + 0.02 * j / 31);
    Problem p = spring;
    p.name = "spring-v0-" + std::to_string(j);
    p.initial.v().col(1) = Vec3(v0, 0, 0);
    p.closed_form = OscillatorMapping{closed_form::Oscillator1D{1, 1, 0, kXi0, v0}, 1, Vec3(10, 0, 0), Vec3::UnitX()};
    p.exact = make_exact_solution(*p.closed_form, p.system, p.initial, p.t0);
    members.push_back(p);
  }
  ConvergenceSettings s;
  s.precisions = {Precision::float_precision};
  const ConvergenceResult r = run_convergence(members, {builtin_integrator("symplectic-euler")}, s, RunControl{2});
  ASSERT_TRUE(r.complete());
  std::vector<double> floors;
  for (const auto& c : r.cases) {
    double smallest = 1e9;
    for (const auto& pt : c.points) smallest = std::min(smallest, pt.error_position);
    EXPECT_GT(c.points.back().error_position, smallest) << c.problem << ": the ladder ended before the floor";
    floors.push_back(smallest);
  }
  std::sort(floors.begin(), floors.end());
  const double median = (floors[3] + floors[4]) / 2;
  EXPECT_GT(median, e_star / 3);
  EXPECT_LT(median, e_star * 3);
}

TEST(ConvergencePrecision, FloatOfAMethodWithoutAFloatFormIsRefusedNamingIt) {
  const std::vector<Problem> problems = {make_problem("spring")};
  ConvergenceSettings s;
  s.precisions = {Precision::float_precision};
  try {
    (void)run_convergence(problems, {builtin_integrator("rk4"), builtin_integrator("implicit-euler")}, s,
                          RunControl{1});
    FAIL() << "implicit-euler in float was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("implicit-euler"), std::string::npos) << what;
    EXPECT_EQ(what.find("rk4"), std::string::npos) << what;
    EXPECT_NE(what.find("only the explicit methods and xpbd"), std::string::npos) << what;
  }
  s.precisions = {Precision::double_precision};
  EXPECT_NO_THROW((void)run_convergence(problems, {builtin_integrator("implicit-euler")}, s, RunControl{1}));
}

}  // namespace odeval

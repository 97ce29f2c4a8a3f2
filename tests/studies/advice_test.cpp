// The dt advisor: its recommendation meets the target when measured again by
// the convergence (or drift) study's own run, never exceeds the stability
// limit, and is within a factor 2 of the largest dt that meets the target,
// found here by bisection.
#include <odeval/problems/catalog.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/advice.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <map>

namespace odeval {

using execution::all_builtin_integrators;
using execution::builtin_integrator;
using execution::IntegratorChoice;
using execution::RunControl;
using output::column;
using output::Table;
using references::output_times;
using references::ProblemReference;
using references::ReferenceRequest;
using references::solve_problem_reference;
using runs::AdviceCase;
using runs::AdvicePoint;
using runs::AdviceResult;
using runs::AdviceSettings;
using runs::AdviceTarget;
using runs::ConvergencePoint;
using runs::DriftCase;
using runs::DriftSettings;
using runs::parse_advice_target;
using runs::run_advice;
using runs::run_convergence_point;
using runs::run_drift;
using runs::run_stability;
using runs::StabilityCase;
using runs::StabilityResult;
using runs::StabilitySettings;
namespace {

TEST(AdviceTarget, ParsesEachKindAndScalesAbsoluteTargets) {
  Problem p = make_problem("spring");
  p.scales.length = 2;
  p.scales.velocity = 4;
  EXPECT_EQ(parse_advice_target("position=1e-3").scaled(p), 1e-3);
  EXPECT_EQ(parse_advice_target("position-m=1e-3").scaled(p), 5e-4);
  EXPECT_EQ(parse_advice_target("velocity=0.02").scaled(p), 0.02);
  EXPECT_EQ(parse_advice_target("velocity-mps=0.02").scaled(p), 0.005);
  const AdviceTarget e = parse_advice_target("energy=1e-6");
  EXPECT_TRUE(e.is_energy());
  EXPECT_EQ(e.text(), "energy <= 1e-06 E_s");
  EXPECT_EQ(parse_advice_target("position-m=0.01").text(), "position <= 0.01 m");
}

TEST(AdviceTarget, RefusesWhatIsNotKindEqualsAPositiveNumber) {
  for (const char* bad : {"position", "positon=1e-3", "position=", "position=-1", "position=0", "position=nan",
                          "position=1e-3x", "energy=inf"}) {
    try {
      (void)parse_advice_target(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--target '") + bad + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected KIND=VALUE"), std::string::npos) << e.what();
    }
  }
}

// The advisor's whole path on a small case (the battery below is too long
// for the sanitizer pass, which runs this one).
TEST(Advice, OnTheSpringEachRecommendationIsARunThatMetTheTargetWithinTheStabilityLimit) {
  AdviceSettings s;
  s.target = parse_advice_target("position=1e-3");
  const std::vector<IntegratorChoice> integrators = {builtin_integrator("symplectic-euler"),
                                                     builtin_integrator("velocity-verlet"), builtin_integrator("rk4")};
  const AdviceResult r = run_advice({make_problem("spring")}, integrators, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 3u);
  for (const AdviceCase& c : r.cases) {
    SCOPED_TRACE(c.integrator + ": " + c.status);
    const AdvicePoint* rec = c.recommendation();
    ASSERT_NE(rec, nullptr);
    EXPECT_FALSE(rec->diverged);
    EXPECT_LE(rec->error, 1e-3);
    ASSERT_TRUE(c.stable_dt.has_value());
    EXPECT_LE(rec->dt, *c.stable_dt);
    EXPECT_TRUE(c.fit_ok);
    EXPECT_EQ(c.status, "fit held");
    // No run that met the target took a larger dt.
    for (const AdvicePoint& pt : c.points) {
      if (pt.meets(1e-3)) {
        EXPECT_LE(pt.dt, rec->dt);
      }
    }
  }
  const Table t = r.table();
  EXPECT_EQ(std::get<bool>(t.rows.at(2).at(column(t, "cheapest"))), true);  // rk4: 120 force evaluations
}

// The error at grid / n, measured again outside the advisor.
using Measure = std::function<AdvicePoint(std::int64_t n)>;

// The smallest n (the largest dt = grid / n) that meets `target`, by
// bisection from `n_meets`, which meets it: halve n until a miss (or n = 1),
// then bisect between the miss and the meet, to 1% of n (finer than the
// factor 2 it is compared with by far).
std::int64_t bisected_smallest_n(const Measure& measure, std::int64_t n_meets, Real target) {
  std::int64_t good = n_meets, bad = 0;
  while (good > 1) {
    const std::int64_t n = (good + 1) / 2;
    if (!measure(n).meets(target)) {
      bad = n;
      break;
    }
    good = n;
  }
  if (bad == 0) return good;
  while (good - bad > std::max<std::int64_t>(1, good / 100)) {
    const std::int64_t mid = bad + (good - bad) / 2;
    (measure(mid).meets(target) ? good : bad) = mid;
  }
  return good;
}

struct Scenario {
  std::string problem;
  std::string target;
  std::optional<Real> periods;  // the span, in the problem's time scale (default: the advisor's)
  int cloth_size = 16;
};

void PrintTo(const Scenario& s, std::ostream* os) { *os << s.problem << " " << s.target; }

class AdviceMeetsItsTarget : public ::testing::TestWithParam<Scenario> {};

TEST_P(AdviceMeetsItsTarget, ForEveryBuiltInIntegratorWithinAFactorTwoOfTheLargestDt) {
  const Scenario& sc = GetParam();
  ProblemOptions options;
  options.cloth_size = sc.cloth_size;
  const Problem p = make_problem(sc.problem, options);
  AdviceSettings s;
  s.target = parse_advice_target(sc.target);
  if (sc.periods) s.t_end = p.t0 + *sc.periods * p.scales.time;
  const auto integrators = all_builtin_integrators();
  const AdviceResult r = run_advice({p}, integrators, s, RunControl{2});
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.cases.size(), integrators.size());

  const Real t_end = s.t_end ? *s.t_end : (s.target.is_energy() ? p.run.drift_t_end : p.run.t_end);
  ProblemReference ref;
  if (!s.target.is_energy()) {
    ref = solve_problem_reference(p, output_times(p.t0, t_end, p.run.output_interval), ReferenceRequest{});
    ASSERT_TRUE(ref.ok()) << ref.failure;
  }
  StabilitySettings stability;
  stability.periods = (t_end - p.t0) / p.scales.time;
  const StabilityResult limits = run_stability({p}, integrators, stability, RunControl{2});

  for (std::size_t i = 0; i < integrators.size(); ++i) {
    const AdviceCase& c = r.cases[i];
    SCOPED_TRACE(c.integrator + ": " + c.status);
    ASSERT_EQ(c.integrator, integrators[i].name);
    const AdvicePoint* rec = c.recommendation();
    ASSERT_NE(rec, nullptr);
    const Measure measure = [&](std::int64_t n) {
      const Real dt = c.grid / static_cast<Real>(n);
      AdvicePoint pt;
      pt.dt = dt;
      if (s.target.is_energy()) {
        DriftSettings d;
        d.dts = {dt};
        d.t_end = t_end;
        d.position_error = false;
        const DriftCase dc = run_drift({p}, {integrators[i]}, d, RunControl{1}).cases.at(0);
        pt.diverged = dc.diverged;
        pt.error = dc.max_energy_error;
      } else {
        const ConvergencePoint cp = run_convergence_point(p, integrators[i], dt, ref);
        pt.diverged = cp.diverged;
        pt.error = s.target.is_velocity() ? cp.error_velocity : cp.error_position;
      }
      return pt;
    };
    const std::int64_t n_rec = std::llround(c.grid / rec->dt);
    ASSERT_NEAR(c.grid / static_cast<Real>(n_rec), rec->dt, 1e-15 * c.grid);
    // Met, when measured again.
    const AdvicePoint again = measure(n_rec);
    EXPECT_FALSE(again.diverged);
    EXPECT_LE(again.error, c.target);
    EXPECT_EQ(again.error, rec->error);  // the same run, bit for bit
    // Never beyond the stability limit over the span (explicit Euler on the
    // undamped spring: "none" in theory, the finite span's figure here).
    const StabilityCase& limit = limits.cases.at(i);
    const auto stable = limit.largest_stable_dt ? limit.largest_stable_dt : limit.finite_span_dt;
    ASSERT_TRUE(stable.has_value());
    EXPECT_LE(rec->dt, *stable);
    // Within a factor 2 of the largest dt (on the grid, and stable) that meets it.
    std::int64_t n_best = bisected_smallest_n(measure, n_rec, c.target);
    while (c.grid / static_cast<Real>(n_best) > *stable) ++n_best;
    const Real best = c.grid / static_cast<Real>(n_best);
    EXPECT_GE(rec->dt, best / 2) << "recommended " << rec->dt << ", largest " << best;
  }
}

INSTANTIATE_TEST_SUITE_P(Problems, AdviceMeetsItsTarget,
                         ::testing::Values(Scenario{"spring", "position=1e-3", {}, 16},
                                           Scenario{"spring", "velocity=1e-3", {}, 16},
                                           Scenario{"kepler-eccentric", "position=1e-2", {}, 16},
                                           Scenario{"cloth", "position=1e-3", {}, 4},
                                           Scenario{"spring", "energy=1e-2", 3, 16}),
                         [](const auto& info) {
                           std::string name = info.param.problem + "_" + info.param.target;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace odeval

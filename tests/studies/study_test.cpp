// The studies on small problems: orders, determinism across jobs and shards,
// diverged runs and failed references as rows.
#include <odeval/core/forces/springs.hpp>
#include <odeval/output/merge.hpp>
#include <odeval/output/output.hpp>
#include <odeval/output/run_record.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>
#include <odeval/runs/stability.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace odeval {

using execution::all_builtin_integrators;
using execution::builtin_integrator;
using execution::RunControl;
using output::Cell;
using output::column;
using output::make_run_identity;
using output::merge_results;
using output::MergedResults;
using output::prepare_output_dir;
using output::run_record;
using output::RunIdentity;
using output::Table;
using output::to_csv;
using output::write_table;
using runs::convergence_ladder;
using runs::ConvergenceResult;
using runs::ConvergenceSettings;
using runs::DriftCase;
using runs::DriftClass;
using runs::DriftResult;
using runs::DriftSample;
using runs::DriftSettings;
using runs::energy_trend;
using runs::run_convergence;
using runs::run_drift;
using runs::run_stability;
namespace {

// The theory of each scheme (docs/integrators.md), written here, not read
// from the code.
const std::map<std::string, int> kTheoryPositionOnly = {{"explicit-euler", 1},
                                                        {"symplectic-euler", 1},
                                                        {"symplectic-euler-x", 1},
                                                        {"velocity-verlet", 2},
                                                        {"rk4", 4},
                                                        {"forest-ruth", 4},
                                                        {"implicit-euler", 1},
                                                        {"implicit-midpoint", 2},
                                                        {"implicit-euler-linear", 1},
                                                        {"implicit-euler-linear-full", 1},
                                                        {"xpbd", 1},
                                                        {"xpbd:substeps=10,iterations=1", 1}};

// A tabular copy with the wall-time column blanked: everything else must be
// bit-identical between runs.
std::string without_wall_time(Table t) {
  const std::size_t c = column(t, "wall_seconds");
  for (auto& row : t.rows) row[c] = Cell{};
  return to_csv(t);
}

class OrdersOn : public ::testing::TestWithParam<std::string> {};

TEST_P(OrdersOn, FittedOrdersMatchTheoryWithinATenth) {
  const std::vector<Problem> problems = {make_problem(GetParam())};
  const ConvergenceResult r = run_convergence(problems, all_builtin_integrators(), {}, RunControl{2});
  ASSERT_TRUE(r.complete());
  for (const auto& c : r.cases) {
    ASSERT_TRUE(c.fit_position.ok) << c.integrator << ": " << c.fit_position.why;
    EXPECT_NEAR(c.fit_position.order, kTheoryPositionOnly.at(c.integrator), 0.1)
        << GetParam() << " " << c.integrator << " (" << c.fit_position.why << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Catalog, OrdersOn, ::testing::Values("spring", "kepler-eccentric"), [](const auto& info) {
  std::string n = info.param;
  for (char& ch : n) ch = ch == '-' ? '_' : ch;
  return n;
});

TEST(Convergence, TablesAreIdenticalForOneAndTwoJobs) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("spring-pair")};
  const auto integrators = all_builtin_integrators();
  const ConvergenceResult one = run_convergence(problems, integrators, {}, RunControl{1});
  const ConvergenceResult two = run_convergence(problems, integrators, {}, RunControl{2});
  EXPECT_EQ(without_wall_time(one.points_table()), without_wall_time(two.points_table()));
  EXPECT_EQ(to_csv(one.fits_table()), to_csv(two.fits_table()));
}

TEST(Convergence, ShardsPartitionTheCasesOfTheFullRun) {
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("free-fall")};
  const auto integrators = all_builtin_integrators();
  const ConvergenceResult full = run_convergence(problems, integrators, {}, RunControl{2});
  std::map<std::string, std::string> merged;
  for (unsigned k = 0; k < 3; ++k) {
    const ConvergenceResult part = run_convergence(problems, integrators, {}, RunControl{1, false, k, 3});
    for (const auto& c : part.cases) {
      ConvergenceResult one;
      one.cases = {c};
      EXPECT_TRUE(merged.emplace(c.problem + "/" + c.integrator, without_wall_time(one.points_table())).second);
    }
  }
  ASSERT_EQ(merged.size(), full.cases.size());
  for (const auto& c : full.cases) {
    ConvergenceResult one;
    one.cases = {c};
    EXPECT_EQ(merged.at(c.problem + "/" + c.integrator), without_wall_time(one.points_table()));
  }
}

TEST(Merge, ShardOutputsMergeIntoTheUnshardedTables) {
  namespace fs = std::filesystem;
  const std::vector<Problem> problems = {make_problem("spring"), make_problem("free-fall")};
  const auto integrators = all_builtin_integrators();
  const ConvergenceResult full = run_convergence(problems, integrators, {}, RunControl{2});
  const DriftResult full_drift = run_drift(problems, integrators, {}, RunControl{2});
  const fs::path root = fs::temp_directory_path() / "odeval-merge-test";
  fs::remove_all(root);
  std::vector<fs::path> dirs;
  for (unsigned k = 0; k < 3; ++k) {
    const RunControl rc{1, false, k, 3};
    const ConvergenceResult part = run_convergence(problems, integrators, {}, rc);
    const DriftResult drift = run_drift(problems, integrators, {}, rc);
    dirs.push_back(root / ("shard" + std::to_string(k)));
    prepare_output_dir(dirs.back());
    // Each shard's run, of one sweep (the same settings but --shard).
    const std::string shard = std::to_string(k) + "/3";
    const RunIdentity run = make_run_identity("study", "odeval study --shard " + shard, {{"--shard", {shard}}},
                                              std::chrono::system_clock::now());
    const nlohmann::json manifest = {{"run", run_record(run, {"convergence", "convergence_fits", "drift"}, shard)}};
    write_table(dirs.back(), part.points_table(), manifest);
    write_table(dirs.back(), part.fits_table(), manifest);
    write_table(dirs.back(), drift.summary_table(), manifest);
  }
  const MergedResults merged = merge_results(dirs);
  ASSERT_EQ(merged.tables.size(), 3u);
  std::map<std::string, std::string> by_name;
  for (const auto& t : merged.tables) by_name[t.name] = t.name == "convergence_fits" ? to_csv(t) : without_wall_time(t);
  EXPECT_EQ(by_name.at("convergence"), without_wall_time(full.points_table()));
  EXPECT_EQ(by_name.at("drift"), without_wall_time(full_drift.summary_table()));
  EXPECT_EQ(by_name.at("convergence_fits"), to_csv(full.fits_table()));
  // The same shard twice is refused, naming the case and both files.
  try {
    (void)merge_results({dirs[0], dirs[0]});
    FAIL() << "overlapping shards were merged";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("overlapping shards"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

TEST(Convergence, ADivergedRunIsARowThatSaysWhereAndIsLeftOutOfTheFit) {
  Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  // Outputs every 3 / w; at dt = 3 / w (h w = 3 > 2) symplectic Euler's map
  // has an eigenvalue of modulus 6.85 and blows up within a few steps.
  p.run.output_interval = 3 / w;
  p.run.t_end = 30 / w;
  ConvergenceSettings s;
  const Real interval = p.run.output_interval;
  s.dts = {interval, interval / 64, interval / 128, interval / 256};
  const ConvergenceResult r = run_convergence({p}, {builtin_integrator("symplectic-euler")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  const auto& c = r.cases[0];
  ASSERT_TRUE(c.points[0].diverged) << "dt " << c.points[0].dt << " h w " << c.points[0].dt * w;
  EXPECT_FALSE(c.fit_position.used[0]);
  EXPECT_TRUE(c.fit_position.ok);
  const Table t = r.points_table();
  const std::string status = std::get<std::string>(t.rows[0][column(t, "status")]);
  EXPECT_EQ(status.rfind("diverged at t = ", 0), 0u) << status;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[0][column(t, "error_position")]));
}

// The first step k at which the state leaves 1000 scales (in position from
// its start, or in speed), found by stepping the integrator here.
std::int64_t first_blow_up_step(const Problem& p, const std::string& integrator, Real h) {
  auto stepper = builtin_integrator(integrator).make();
  State s = p.initial;
  for (std::int64_t k = 1; k < 1000; ++k) {
    stepper->step(p.system, s, p.t0 + static_cast<Real>(k - 1) * h, h);
    for (Index i = 0; i < s.size(); ++i) {
      if ((s.x().col(i) - p.initial.x().col(i)).norm() > 1e3 * p.scales.length ||
          s.v().col(i).norm() > 1e3 * p.scales.velocity) {
        return k;
      }
    }
  }
  return -1;
}

TEST(Convergence, ABlowUpIsReportedAtTheStepItHappensNotAtTheNextOutput) {
  Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  const Real h = 3 / w;  // |eigenvalue| 6.85 a step: 1000 scales within a few steps
  p.run.output_interval = 20 * h;
  p.run.t_end = 40 * h;
  ConvergenceSettings s;
  s.dts = {h, h / 2};
  const std::int64_t k = first_blow_up_step(p, "symplectic-euler", h);
  ASSERT_GT(k, 1);
  ASSERT_LT(k, 20) << "the blow-up must come before the first output for this test to say anything";
  const ConvergenceResult r = run_convergence({p}, {builtin_integrator("symplectic-euler")}, s, RunControl{1});
  const auto& pt = r.cases.at(0).points.at(0);
  ASSERT_TRUE(pt.diverged);
  EXPECT_EQ(pt.diverged_at, p.t0 + static_cast<Real>(k) * h);
  EXPECT_EQ(pt.steps, k);
  const Table t = r.points_table();
  std::ostringstream expected;
  expected.precision(6);
  expected << "diverged at t = " << pt.diverged_at;
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "status")]), expected.str());
}

TEST(Drift, ABlowUpIsReportedAtTheStepItHappensNotAtTheNextSample) {
  Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.dts = {3 / w};
  s.t_end = p.t0 + 200 * s.dts[0];
  s.samples = 4;  // one every 50 steps
  s.position_error = false;
  const std::int64_t k = first_blow_up_step(p, "symplectic-euler", s.dts[0]);
  ASSERT_GT(k, 1);
  ASSERT_LT(k, 40);
  const DriftResult r = run_drift({p}, {builtin_integrator("symplectic-euler")}, s, RunControl{1});
  const auto& c = r.cases.at(0);
  ASSERT_TRUE(c.diverged);
  EXPECT_EQ(c.diverged_at, p.t0 + static_cast<Real>(k) * s.dts[0]);
  EXPECT_TRUE(c.samples.empty()) << "no sample comes before the blow-up, so none may be in the series";
}

TEST(Convergence, AFailedReferenceIsARowNamingTheSolversFlag) {
  ConvergenceSettings s;
  s.reference = "cvode-adams";
  s.reference_max_steps = 2;
  const ConvergenceResult r =
      run_convergence({make_problem("kepler-eccentric")}, {builtin_integrator("rk4")}, s, RunControl{1});
  EXPECT_FALSE(r.complete());
  const Table t = r.points_table();
  const std::string status = std::get<std::string>(t.rows[0][column(t, "status")]);
  EXPECT_NE(status.find("CV_TOO_MUCH_WORK"), std::string::npos) << status;
}

TEST(Convergence, RejectsBadLaddersBeforeRunning) {
  const Problem p = make_problem("spring");
  auto message = [&](ConvergenceSettings s) {
    try {
      (void)convergence_ladder(p, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ConvergenceSettings s;
  s.dts = {-0.1};
  EXPECT_NE(message(s).find("--dt: expected a finite value > 0"), std::string::npos);
  s.dts = {std::nan("")};
  EXPECT_NE(message(s).find("--dt: expected a finite value > 0"), std::string::npos);
  s.dts = {10 * p.run.t_end};
  EXPECT_NE(message(s).find("longer than the time span"), std::string::npos);
  s.dts = {p.run.output_interval / 3.7};
  EXPECT_NE(message(s).find("does not divide"), std::string::npos);
  s.dts = {};
  s.levels = 1;
  EXPECT_NE(message(s).find("--levels: expected at least 2"), std::string::npos);
}

TEST(Drift, SymplecticIsBoundedAndExplicitEulerGrowsOnTheSpring) {
  const auto r = run_drift({make_problem("spring")},
                           {builtin_integrator("symplectic-euler"), builtin_integrator("velocity-verlet"),
                            builtin_integrator("explicit-euler")},
                           {}, RunControl{2});
  ASSERT_EQ(r.cases.size(), 3u);
  EXPECT_EQ(r.cases[0].fit.kind, DriftClass::bounded);
  EXPECT_EQ(r.cases[1].fit.kind, DriftClass::bounded);
  EXPECT_NE(r.cases[2].fit.kind, DriftClass::bounded);
}

TEST(Drift, ARunWhoseStepDoesNotDivideItsSpanSaysWhereItEnds) {
  const Problem p = make_problem("spring");
  DriftSettings s;
  s.t_end = p.t0 + 1;
  s.dts = {0.3, 0.25};  // 0.3 goes into 1 three times and a third; 0.25 four times
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("velocity-verlet")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.cases[0].t_end, p.t0 + 3 * 0.3);
  EXPECT_NEAR(r.cases[0].t_end_miss, -0.1, 1e-12);
  EXPECT_EQ(r.cases[1].t_end_miss, 0);
  const Table t = r.summary_table();
  EXPECT_EQ(std::get<Real>(t.rows[0][column(t, "t_end")]), r.cases[0].t_end);
  std::string notes;
  for (const auto& n : t.notes) notes += n + "\n";
  EXPECT_NE(notes.find("t_end is t0 + n dt"), std::string::npos) << notes;
}

TEST(Drift, SampleTimesCoverThePhaseOfTheOrbitInsteadOfLockingOntoIt) {
  // The spring's drift run is 300 periods with 240 samples: evenly spaced,
  // they would fall every 1.25 periods, at four phases only, and an energy
  // error that oscillates within the period would be seen at those four.
  const Problem p = make_problem("spring");
  const Real period = 2 * std::acos(-1.0) / *p.max_frequency;
  ASSERT_NEAR((p.run.drift_t_end - p.t0) / period, 300, 1e-9);
  DriftSettings s;
  s.position_error = false;
  const DriftResult r = run_drift({p}, {builtin_integrator("velocity-verlet")}, s, RunControl{1});
  std::vector<Real> phases;
  for (const auto& smp : r.cases.at(0).samples) {
    const Real cycles = (smp.t - p.t0) / period;
    phases.push_back(cycles - std::floor(cycles));
  }
  ASSERT_EQ(phases.size(), 240u);
  std::sort(phases.begin(), phases.end());
  Real widest_gap = 1 - phases.back() + phases.front();
  for (std::size_t i = 1; i < phases.size(); ++i) widest_gap = std::max(widest_gap, phases[i] - phases[i - 1]);
  // 240 phases spread over the period leave gaps of a few thousandths; the
  // four phases of even spacing leave gaps of a quarter.
  EXPECT_LT(widest_gap, 0.05);
}

TEST(Drift, AnEnergyErrorOfHalfTheScaleIsADivergenceNotABound) {
  // Explicit Euler's Kepler orbit spirals out towards E = 0, where
  // |E - E0| / |E0| would saturate at 1 and look bounded.
  const auto r =
      run_drift({make_problem("kepler-circular")}, {builtin_integrator("explicit-euler")}, {}, RunControl{1});
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_EQ(r.cases[0].fit.kind, DriftClass::diverged);
  const Table t = r.summary_table();
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "status")]).rfind("diverged at t = ", 0), 0u);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[0][column(t, "max_rel_energy_error")]));
}

TEST(Drift, BackwardEulerLosesTheOscillatorsEnergyExactlyAsTheoryAndTheMidpointRuleKeepsIt) {
  // Backward Euler on x'' = -w^2 x multiplies the energy by 1 / (1 + (h w)^2)
  // every step (a linear spring's energy is quadratic): at step n the signed
  // change is E0 ((1 + (h w)^2)^-n - 1) / E_s, below zero at every sample.
  const Problem p = make_problem("spring");
  const Real w = *p.max_frequency;
  DriftSettings s;
  s.dts = {0.05 / w};
  s.periods = 20;
  const auto r =
      run_drift({p}, {builtin_integrator("implicit-euler"), builtin_integrator("implicit-midpoint")}, s, RunControl{1});
  ASSERT_EQ(r.cases.size(), 2u);
  const DriftCase& be = r.cases[0];
  const Real h = s.dts[0], e0 = p.system.energy(p.initial, p.t0);
  ASSERT_FALSE(be.samples.empty());
  for (const auto& smp : be.samples) {
    const Real n = std::round((smp.t - p.t0) / h);
    const Real expected = e0 * (std::pow(1 + h * w * h * w, -n) - 1) / p.scales.energy;
    EXPECT_NEAR(smp.energy_change, expected, 1e-9 * std::abs(expected) + 1e-14) << "t = " << smp.t;
  }
  EXPECT_STREQ(energy_trend(be.samples), "loss");
  // The midpoint rule conserves quadratic invariants: its change is rounding.
  EXPECT_STREQ(energy_trend(r.cases[1].samples), "rounding");
  const Table t = r.summary_table();
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "energy_trend")]), "loss");
  const Table series = r.series_table();
  EXPECT_LT(std::get<Real>(series.rows.back()[column(series, "energy_change")]), 0.0 + 1e-11);
}

TEST(Drift, TheEnergyTrendIsTheSignOfEveryChangeBeyondRounding) {
  const auto trend = [](std::vector<Real> changes) {
    std::vector<DriftSample> samples;
    for (std::size_t k = 0; k < changes.size(); ++k)
      samples.push_back({static_cast<Real>(k), std::abs(changes[k]), 0, changes[k]});
    return std::string(energy_trend(samples));
  };
  EXPECT_EQ(trend({-1e-3, -2e-3, -1e-12, 3e-12}), "loss");  // signs at the rounding level are noise
  EXPECT_EQ(trend({1e-5, 2e-5}), "gain");
  EXPECT_EQ(trend({-1e-5, 2e-5}), "mixed");
  EXPECT_EQ(trend({-1e-12, 5e-12}), "rounding");
}

TEST(Stability, LargestStableDtMatchesTheOscillatorLimits) {
  const auto r = run_stability({make_problem("spring")},
                               {builtin_integrator("symplectic-euler"), builtin_integrator("symplectic-euler-x"),
                                builtin_integrator("velocity-verlet"), builtin_integrator("rk4"),
                                builtin_integrator("forest-ruth"), builtin_integrator("explicit-euler")},
                               {}, RunControl{2});
  // Linear limits of h w (docs/integrators.md): 2, 2, 2, 2 sqrt(2), 1.5734.
  // Never above the limit (bisection to 0.1%); at most 3% below it, because
  // the factor-10 bound is met a little early as the discrete orbit's
  // invariant ellipse elongates near the limit.
  const Real w = *make_problem("spring").max_frequency;
  const Real limits[] = {2.0, 2.0, 2.0, 2 * std::sqrt(2.0), 1.5734};
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(r.cases[i].largest_stable_dt) << r.cases[i].integrator;
    const Real hw = *r.cases[i].largest_stable_dt * w;
    EXPECT_LE(hw, limits[i] * 1.001) << r.cases[i].integrator;
    EXPECT_GE(hw, limits[i] * 0.97) << r.cases[i].integrator;
  }
  // Explicit Euler has no stable h in theory ("none"); over a finite span S
  // it stays within the bound while its amplitude growth exp(h w^2 S / 2)
  // stays below 9 to 10 (|x - x0| <= 10 L is met when the amplitude reaches
  // 9 L, |v| <= 10 V at 10 L): h w^2 S between ln 81 and ln 100, with 5%
  // margin. That figure is a note, not the limit.
  EXPECT_FALSE(r.cases[5].largest_stable_dt);
  ASSERT_TRUE(r.cases[5].finite_span_dt);
  const Real growth = *r.cases[5].finite_span_dt * w * w * r.cases[5].span;
  EXPECT_GE(growth, std::log(81.0) * 0.95);
  EXPECT_LE(growth, std::log(100.0) * 1.05);
  EXPECT_FALSE(r.cases[5].theoretical_dt);
  // The bracket started at theory +-2% and held: 2 runs, then 6 bisections
  // from 4% to 0.1%.
  EXPECT_LE(r.cases[0].runs, 8);
}

// The bracket only starts at the theoretical limit: a wrong theory (a
// problem stating twice or half its frequency) widens it, and the measured
// limit is the same.
TEST(Stability, AWrongTheoreticalLimitOnlyCostsRuns) {
  const Problem spring = make_problem("spring");
  const Real w = *spring.max_frequency;
  const auto measured = [&](Real stated) {
    Problem p = spring;
    p.max_frequency = stated;
    const auto r = run_stability({p}, {builtin_integrator("velocity-verlet")}, {}, RunControl{1});
    EXPECT_TRUE(r.cases[0].theoretical_dt);
    return r.cases[0].largest_stable_dt.value_or(0) * w;
  };
  const Real right = measured(w);
  for (const Real stated : {2 * w, w / 2}) {
    const Real hw = measured(stated);
    EXPECT_NEAR(hw, right, 2e-3 * right) << stated;  // both within the bisection's 0.1% of the limit
    EXPECT_LE(hw, 2 * 1.001);
    EXPECT_GE(hw, 2 * 0.97);
  }
}

}  // namespace
}  // namespace odeval

// The gates-file reader: every rejection names the place and says what was
// expected; the default gates cover what the gates issue asks for.
#include <odeval/gates/gate_run.hpp>
#include <odeval/problems/catalog.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace odeval {

using gates::builtin_gate_environment;
using gates::check_gates;
using gates::default_gates;
using gates::Gate;
using gates::GateEnvironment;
using gates::GateFile;
using gates::GateFileError;
using gates::GateMetric;
using gates::GateReport;
using gates::parse_gates;
using gates::read_gates;
using gates::run_gates;
using output::column;
using output::Table;
namespace {

// The message of the GateFileError that `f` throws ("" when none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const GateFileError& e) {
    return e.what();
  }
  return "";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { (void)parse_gates(text, "g.json"); });
}

std::string one_gate(const std::string& body) { return R"({"schema_version": 1, "gates": [)" + body + "]}"; }

TEST(GateFile, ReadsAGateWithItsDefaults) {
  const GateFile f = parse_gates(
      one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 3.8, "max": 4.2})"), "g.json");
  ASSERT_EQ(f.gates.size(), 1u);
  const Gate& g = f.gates[0];
  EXPECT_EQ(g.name, "spring/rk4/order");
  EXPECT_EQ(g.where, "/gates/0");
  EXPECT_EQ(g.metric, GateMetric::order);
  EXPECT_EQ(g.component, "position");
  EXPECT_DOUBLE_EQ(*g.min, 3.8);
  EXPECT_FALSE(g.dt);
}

TEST(GateFile, MalformedJsonGivesLineAndColumn) {
  const std::string e = parse_error("{\"schema_version\": 1,\n \"gates\": [,]}");
  EXPECT_NE(e.find("g.json:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
}

TEST(GateFile, WrongSchemaVersion) {
  const std::string e = parse_error(R"({"schema_version": 2, "gates": []})");
  EXPECT_NE(e.find("/schema_version: expected 1, found the number 2"), std::string::npos) << e;
}

TEST(GateFile, EmptyGateList) {
  EXPECT_NE(parse_error(R"({"schema_version": 1, "gates": []})").find("/gates: expected at least one gate"),
            std::string::npos);
}

TEST(GateFile, UnknownKeySuggestsTheKnownOne) {
  const std::string e =
      parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "order", "mni": 1, "max": 2})"));
  EXPECT_NE(e.find("/gates/0/mni: unknown key 'mni'; did you mean 'min'?"), std::string::npos) << e;
}

TEST(GateFile, UnknownMetricListsTheMetrics) {
  const std::string e = parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "ordr"})"));
  EXPECT_NE(e.find("/gates/0/metric: unknown metric 'ordr'; did you mean 'order'?"), std::string::npos) << e;
  EXPECT_NE(e.find("stable_dt"), std::string::npos) << e;
}

TEST(GateFile, MissingBound) {
  const std::string e =
      parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "energy_error", "dt": 0.1})"));
  EXPECT_NE(e.find("/gates/0: missing required key 'max'"), std::string::npos) << e;
}

TEST(GateFile, SignedMetricsTakeEitherBoundOfEitherSign) {
  const GateFile f = parse_gates(one_gate(R"(
    {"problem": "spring", "integrator": "symplectic-euler", "metric": "energy_change_mean", "dt": 0.1, "max": -0.01},
    {"problem": "free-fall", "integrator": "explicit-euler", "metric": "position_bias", "dt": 0.02,
     "direction": [0, 1, 0], "min": 0.001},
    {"problem": "spring", "integrator": "rk4", "metric": "phase_error", "dt": 0.1, "min": -1, "max": -0.001})"),
                                 "g.json");
  ASSERT_EQ(f.gates.size(), 3u);
  EXPECT_EQ(f.gates[0].metric, GateMetric::energy_change_mean);
  EXPECT_DOUBLE_EQ(*f.gates[0].max, -0.01);
  EXPECT_FALSE(f.gates[0].min);
  EXPECT_EQ(*f.gates[1].direction, Vec3(0, 1, 0));
  EXPECT_NO_THROW(check_gates(f, builtin_gate_environment()));

  const std::string none =
      parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "phase_error", "dt": 0.1})"));
  EXPECT_NE(none.find("/gates/0: metric 'phase_error' needs a bound: expected 'min', 'max' or both"), std::string::npos)
      << none;
  const std::string skew = parse_error(one_gate(
      R"({"problem": "free-fall", "integrator": "rk4", "metric": "position_bias", "dt": 0.1, "direction": [1, 1, 0], "max": 0})"));
  EXPECT_NE(skew.find("/gates/0/direction: expected a unit vector"), std::string::npos) << skew;
  const std::string stray = parse_error(one_gate(
      R"({"problem": "spring", "integrator": "rk4", "metric": "phase_error", "dt": 0.1, "max": 0, "direction": [1, 0, 0]})"));
  EXPECT_NE(stray.find("/gates/0/direction: key 'direction' does not apply to metric 'phase_error'"), std::string::npos)
      << stray;
}

TEST(GateFile, APhaseGateNeedsAnUndampedOscillator) {
  const GateFile f = parse_gates(
      one_gate(R"({"problem": "kepler-circular", "integrator": "rk4", "metric": "phase_error", "dt": 0.1, "max": 0})"),
      "g.json");
  const std::string e = error_of([&] { check_gates(f, builtin_gate_environment()); });
  EXPECT_NE(e.find("/gates/0/metric: 'kepler-circular' is not an undamped oscillator"), std::string::npos) << e;
}

TEST(GateFile, KeyThatDoesNotApplyToTheMetric) {
  const std::string e = parse_error(
      one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 1, "max": 2, "dt": 0.1})"));
  EXPECT_NE(e.find("/gates/0/dt: key 'dt' does not apply to metric 'order'"), std::string::npos) << e;
}

TEST(GateFile, ReferenceGatesNameAReferenceNotAnIntegrator) {
  const std::string e = parse_error(
      one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "reference_agreement", "max": 1e-9})"));
  EXPECT_NE(e.find("missing required key 'reference'"), std::string::npos) << e;
}

TEST(GateFile, BoundsInTheWrongOrder) {
  const std::string e =
      parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 4, "max": 3})"));
  EXPECT_NE(e.find("/gates/0/max: expected a bound above min = 4, found 3"), std::string::npos) << e;
}

TEST(GateFile, NegativeErrorBound) {
  const std::string e = parse_error(
      one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "energy_error", "dt": 0.1, "max": -1})"));
  EXPECT_NE(e.find("/gates/0/max: expected a finite number > 0, found the number -1"), std::string::npos) << e;
}

TEST(GateFile, TwoSpans) {
  const std::string e = parse_error(one_gate(
      R"({"problem": "spring", "integrator": "rk4", "metric": "energy_error", "dt": 0.1, "max": 1, "t_end": 5, "periods": 2})"));
  EXPECT_NE(e.find("/gates/0/periods: expected either 't_end' or 'periods', found both"), std::string::npos) << e;
}

TEST(GateFile, DuplicateNames) {
  const std::string g = R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 3, "max": 5})";
  const std::string e = parse_error(one_gate(g + "," + g));
  EXPECT_NE(e.find("/gates/1: duplicate gate name 'spring/rk4/order' (first at /gates/0)"), std::string::npos) << e;
}

TEST(GateFile, UnreadableFile) {
  const std::string e = error_of([] { (void)read_gates("/nonexistent/gates.json"); });
  EXPECT_NE(e.find("/nonexistent/gates.json: cannot open the gates file"), std::string::npos) << e;
}

std::string check_error(const std::string& body) {
  return error_of([&] { check_gates(parse_gates(one_gate(body), "g.json"), builtin_gate_environment()); });
}

TEST(GateCheck, UnknownProblemSuggestsTheKnownOne) {
  const std::string e =
      check_error(R"({"problem": "sprng", "integrator": "rk4", "metric": "order", "min": 3, "max": 5})");
  EXPECT_NE(e.find("/gates/0/problem: unknown problem 'sprng'; did you mean 'spring'?"), std::string::npos) << e;
}

TEST(GateCheck, UnknownIntegrator) {
  const std::string e =
      check_error(R"({"problem": "spring", "integrator": "leapfrog", "metric": "order", "min": 1, "max": 3})");
  EXPECT_NE(e.find("/gates/0/integrator: unknown integrator 'leapfrog'"), std::string::npos) << e;
  EXPECT_NE(e.find("velocity-verlet"), std::string::npos) << e;
}

TEST(GateCheck, MomentumOnAProblemThatDoesNotConserveIt) {
  const std::string e =
      check_error(R"({"problem": "spring", "integrator": "rk4", "metric": "momentum_drift", "dt": 0.1, "max": 1e-10})");
  EXPECT_NE(e.find("/gates/0/metric: 'spring' does not conserve momentum"), std::string::npos) << e;
}

TEST(GateCheck, ReferenceGateNeedsAClosedForm) {
  const std::string e = check_error(
      R"({"problem": "figure-eight", "reference": "cvode-adams", "metric": "reference_agreement", "max": 1e-9})");
  EXPECT_NE(e.find("/gates/0/problem: 'figure-eight' has no closed form"), std::string::npos) << e;
}

TEST(GateCheck, LadderThatDoesNotDivideTheOutputInterval) {
  const std::string e = check_error(
      R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 3, "max": 5, "dt_max": 0.1234567})");
  EXPECT_NE(e.find("/gates/0/dt_max:"), std::string::npos) << e;
  EXPECT_NE(e.find("does not divide"), std::string::npos) << e;
}

TEST(GateCheck, StepLongerThanTheSpan) {
  const std::string e = check_error(
      R"({"problem": "spring", "integrator": "rk4", "metric": "energy_error", "dt": 10, "periods": 1, "max": 1})");
  EXPECT_NE(e.find("/gates/0/dt: dt = 10 is longer than the span"), std::string::npos) << e;
}

// What the default file must cover: every built-in integrator on spring,
// both driven springs, free-fall, kepler-eccentric and cloth, and every reference the
// studies use on every problem with a closed form.
TEST(DefaultGates, CoverTheBuiltInIntegratorsAndTheReferences) {
  const GateFile f = default_gates();
  const GateEnvironment env = builtin_gate_environment();
  EXPECT_NO_THROW(check_gates(f, env));
  std::set<std::pair<std::string, std::string>> gated;
  for (const Gate& g : f.gates) gated.insert({g.problem, g.integrator.empty() ? g.reference : g.integrator});
  for (const std::string problem :
       {"spring", "spring-driven", "spring-driven-damped", "free-fall", "kepler-eccentric", "cloth"}) {
    for (const auto& choice : env.integrators) {
      EXPECT_TRUE(gated.count({problem, choice.name})) << problem << " / " << choice.name;
    }
  }
  for (const auto& entry : problem_catalog()) {
    if (!make_problem(entry.name).exact) continue;
    for (const std::string reference : {"cvode-adams", "cvode-bdf", "gsl-rk8pd"}) {
      EXPECT_TRUE(gated.count({std::string(entry.name), reference})) << entry.name << " / " << reference;
    }
  }
  for (const Gate& g : f.gates) EXPECT_FALSE(g.why.empty()) << g.name << " states no theory";
}

TEST(GateRun, VerdictsAndJUnit) {
  // One gate that holds and one that cannot (explicit Euler is not second order).
  const GateFile f = parse_gates(one_gate(R"(
    {"problem": "spring", "integrator": "explicit-euler", "metric": "order", "min": 0.8, "max": 1.2},
    {"name": "euler <is> second & order", "problem": "spring", "integrator": "explicit-euler", "metric": "order",
     "min": 1.8, "max": 2.2, "why": "it is not"})"),
                                 "g.json");
  const GateReport r = run_gates(f, builtin_gate_environment(), {});
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.results[0].pass);
  EXPECT_FALSE(r.results[1].pass);
  EXPECT_EQ(r.failures(), 1u);
  EXPECT_NEAR(*r.results[0].measured, 1, 0.2);
  // Both gates read one convergence run.
  EXPECT_EQ(r.results[0].measured, r.results[1].measured);
  const std::string xml = r.junit_xml();
  EXPECT_NE(xml.find(R"(tests="2" failures="1")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(name="euler &lt;is&gt; second &amp; order")"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"order: measured"), std::string::npos) << xml;
  const Table t = r.table();
  EXPECT_EQ(std::get<std::string>(t.rows[1][column(t, "verdict")]), "FAIL");
}

// A gate's precision: float runs the integrator in float (its own run,
// its own default name), a bad value lists the choices, a reference or a
// method without a float form is refused by name.
TEST(GateFile, PrecisionSelectsTheScalarOfTheRun) {
  const GateFile f = parse_gates(one_gate(R"(
    {"problem": "spring", "integrator": "velocity-verlet", "metric": "order", "min": 1.8, "max": 2.2},
    {"problem": "spring", "integrator": "velocity-verlet", "metric": "order", "min": 1.8, "max": 2.2,
     "precision": "float"})"),
                                 "g.json");
  ASSERT_EQ(f.gates.size(), 2u);
  EXPECT_EQ(f.gates[0].precision, runs::Precision::double_precision);
  EXPECT_EQ(f.gates[1].precision, runs::Precision::float_precision);
  EXPECT_EQ(f.gates[1].name, "spring/velocity-verlet/float/order");
  const GateReport r = run_gates(f, builtin_gate_environment(), {});
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.results[0].pass) << r.results[0].measured_text;
  EXPECT_TRUE(r.results[1].pass) << r.results[1].measured_text;
  // Two runs, one per scalar: float's rounding moves its fitted order.
  EXPECT_NE(*r.results[0].measured, *r.results[1].measured);
  const Table t = r.table();
  EXPECT_EQ(std::get<std::string>(t.rows[1][column(t, "precision")]), "float");
  EXPECT_EQ(std::get<std::string>(t.rows[0][column(t, "precision")]), "double");
}

TEST(GateFile, PrecisionErrorsNameTheValueTheReferenceOrTheMethod) {
  EXPECT_NE(parse_error(one_gate(R"({"problem": "spring", "integrator": "rk4", "metric": "order", "min": 3,
      "max": 5, "precision": "half"})"))
                .find("/gates/0/precision"),
            std::string::npos);
  const std::string reference = parse_error(one_gate(
      R"({"problem": "spring", "reference": "cvode-adams", "metric": "reference_agreement", "max": 1e-9,
          "precision": "float"})"));
  EXPECT_NE(reference.find("/gates/0/precision: a reference is gated in double only"), std::string::npos) << reference;
  const std::string implicit = check_error(
      R"({"problem": "spring", "integrator": "implicit-euler", "metric": "order", "min": 0.8, "max": 1.2,
          "precision": "float"})");
  EXPECT_NE(implicit.find("/gates/0/precision: 'implicit-euler' has no float form"), std::string::npos) << implicit;
}

}  // namespace
}  // namespace odeval

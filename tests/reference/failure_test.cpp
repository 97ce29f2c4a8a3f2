// Failures: a run made to fail throws ReferenceFailure naming the solver's
// flag and the time reached (no crash; the sanitizer build checks for leaks),
// an exception thrown inside a force reaches the caller unchanged, and bad
// arguments are rejected.

#include "reference_test_support.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace odeval::testing {
namespace {

TEST(Failure, CvodeTooMuchWorkNamesTheFlagAndTheTimeReached) {
  const ExactProblem p = kepler(0.6, 1);
  for (const char* name : {"cvode-adams", "cvode-bdf"}) {
    ReferenceOptions options;
    options.max_steps = 5;
    const auto reference = make_reference(name, options);
    const std::vector<Real> times{p.span};
    try {
      (void)reference->solve(p.system, p.initial, 0, times);
      ADD_FAILURE() << name << ": expected a ReferenceFailure";
    } catch (const ReferenceFailure& e) {
      EXPECT_EQ(e.flag(), "CV_TOO_MUCH_WORK") << e.what();
      EXPECT_EQ(e.solver(), name);
      EXPECT_GT(e.time_reached(), 0) << e.what();
      EXPECT_LT(e.time_reached(), p.span) << e.what();
      EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
    }
  }
}

// A cap of half the run's steps on every one of 100 output intervals must not
// fail: the cap is per interval (as CVODE's mxstep and GSL's nmax per call),
// not a total over the run.
void expect_step_cap_per_interval(const char* name) {
  const ExactProblem p = spring_oscillator(1, 1, 0, 1, 0, 2);
  const std::vector<Real> times = output_times(p.span, 100);
  const long total = make_reference(name)->solve(p.system, p.initial, 0, times).statistics.steps;
  ASSERT_GT(total, 20) << name;
  ReferenceOptions options;
  options.max_steps = total / 2;
  long capped = 0;
  EXPECT_NO_THROW(capped = make_reference(name, options)->solve(p.system, p.initial, 0, times).statistics.steps)
      << name;
  EXPECT_EQ(capped, total) << name;
}

TEST(Failure, CvodeStepCapIsPerOutputInterval) {
  expect_step_cap_per_interval("cvode-adams");
  expect_step_cap_per_interval("cvode-bdf");
}

TEST(Failure, GslMaxStepsNamesTheStatusAndTheTimeReached) {
  const ExactProblem p = kepler(0.6, 1);
  for (const char* name : {"gsl-rk8pd", "gsl-rkf45", "gsl-msbdf"}) {
    ReferenceOptions options;
    options.max_steps = 5;
    const auto reference = make_reference(name, options);
    const std::vector<Real> times{p.span / 2, p.span};
    try {
      (void)reference->solve(p.system, p.initial, 0, times);
      ADD_FAILURE() << name << ": expected a ReferenceFailure";
    } catch (const ReferenceFailure& e) {
      EXPECT_EQ(e.flag(), "GSL_EMAXITER") << e.what();
      EXPECT_EQ(e.solver(), name);
      EXPECT_GT(e.time_reached(), 0) << e.what();
      EXPECT_LT(e.time_reached(), p.span / 2) << e.what();
    }
  }
}

TEST(Failure, GslStepCapIsPerOutputInterval) {
  expect_step_cap_per_interval("gsl-rk8pd");
  expect_step_cap_per_interval("gsl-rkf45");
}

// A force that works for a while and then throws, as a buggy force might.
class ThrowingForce final : public Force {
 public:
  explicit ThrowingForce(int calls_before_throw) : remaining_(std::make_shared<int>(calls_before_throw)) {}
  [[nodiscard]] std::string describe() const override { return "throws"; }
  void accumulate(const ForceInput& /*in*/, Points /*f*/) const override {
    if ((*remaining_)-- <= 0) throw std::domain_error("force model failed");
  }
  [[nodiscard]] Real potential_energy(const ForceInput& /*in*/) const override { return 0; }
  void add_jacobian(const ForceInput& /*in*/, JacobianSink& /*sink*/) const override {}
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override { return 0; }

 private:
  std::shared_ptr<int> remaining_;  // shared: the Force interface is const
};

TEST(Failure, AnExceptionInACallbackReachesTheCaller) {
  for (const char* name : {"cvode-adams", "cvode-bdf", "gsl-rk8pd", "gsl-msbdf"}) {
    ExactProblem p = spring_oscillator(1, 1, 0, 1, 0, 1);
    p.system.add(std::make_shared<ThrowingForce>(20));
    EXPECT_THROW((void)make_reference(name)->solve(p.system, p.initial, 0, output_times(p.span, 10)), std::domain_error)
        << name;
  }
}

TEST(Failure, BadTimesAndStatesAreRejected) {
  const ExactProblem p = spring_oscillator(1, 1, 0, 1, 0, 1);
  for (const auto& entry : reference_catalog()) {
    const auto r = entry.make({});
    const std::vector<Real> decreasing{1, 0.5};
    const std::vector<Real> before_t0{-1, 1};
    const std::vector<Real> repeated{1, 1};
    EXPECT_THROW((void)r->solve(p.system, p.initial, 0, decreasing), std::invalid_argument) << entry.name;
    EXPECT_THROW((void)r->solve(p.system, p.initial, 0, before_t0), std::invalid_argument) << entry.name;
    EXPECT_THROW((void)r->solve(p.system, p.initial, 0, repeated), std::invalid_argument) << entry.name;
    const std::vector<Real> ok{1};
    EXPECT_THROW((void)r->solve(p.system, State(3), 0, ok), std::invalid_argument) << entry.name;
  }
}

TEST(Failure, BadOptionsAreRejected) {
  ReferenceOptions negative;
  negative.relative_tolerance = -1;
  ReferenceOptions bad_scale;
  bad_scale.length_scale = 0;
  for (const auto& entry : reference_catalog()) {
    EXPECT_THROW((void)entry.make(negative), std::invalid_argument) << entry.name;
    EXPECT_THROW((void)entry.make(bad_scale), std::invalid_argument) << entry.name;
  }
  ReferenceOptions solver;
  solver.linear_solver = "lapack";
  EXPECT_THROW((void)make_reference("cvode-bdf", solver), std::invalid_argument);
  ReferenceOptions order;
  order.max_order = 6;
  EXPECT_THROW((void)make_reference("cvode-bdf", order), std::invalid_argument);
  order.max_order = 13;
  EXPECT_THROW((void)make_reference("cvode-adams", order), std::invalid_argument);
}

}  // namespace
}  // namespace odeval::testing

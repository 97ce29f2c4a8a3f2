// GSL's classical Runge-Kutta stepper, gsl_odeiv2_step_rk4, applied with
// gsl_odeiv2_step_apply at a fixed h on the plain copy of the damped cloth:
//   gsl/rk4/<cloth>
// GSL's rk4 step also estimates its error by step doubling (one step of h
// and two of h/2, the result is the two half steps'), so one apply costs
// about 11 evaluations where the core's rk4 takes 4: evals_per_step says
// how many, particle_eval gives the cost per evaluation.

#include "measurement.hpp"
#include "plain_state.hpp"
#include "registration.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::bench {

namespace {

constexpr std::array<std::string_view, 3> kCases = {"cloth16", "cloth64", "cloth256"};

struct StepDeleter {
  void operator()(gsl_odeiv2_step* step) const noexcept { gsl_odeiv2_step_free(step); }
};
using StepPtr = std::unique_ptr<gsl_odeiv2_step, StepDeleter>;

struct RightHandSide {
  const PlainSpringSystem* plain;
  std::uint64_t evaluations = 0;
};

int gsl_derivative(double /*t*/, const double y[], double dydt[], void* params) noexcept {
  auto& rhs = *static_cast<RightHandSide*>(params);
  ++rhs.evaluations;
  plain_derivative(*rhs.plain, y, dydt);
  return GSL_SUCCESS;
}

void step_gsl_rk4(benchmark::State& state, const BenchCase& c) {
  const std::vector<double> y0 = plain_state(c.initial);
  std::vector<double> y = y0;
  std::vector<double> error(y.size());
  RightHandSide rhs{&*c.plain};
  // GSL keeps no pointer to the system between calls: a local is enough.
  gsl_odeiv2_system system{gsl_derivative, nullptr, y.size(), &rhs};
  const StepPtr step(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, y.size()));
  if (!step) {
    state.SkipWithError("gsl_odeiv2_step_alloc returned NULL");
    return;
  }
  std::int64_t since_restart = 0;
  for (auto _ : state) {
    if (since_restart == kStepsBetweenRestarts) {
      std::copy(y0.begin(), y0.end(), y.begin());
      gsl_odeiv2_step_reset(step.get());
      since_restart = 0;
    }
    const int status = gsl_odeiv2_step_apply(step.get(), static_cast<double>(since_restart) * c.dt, c.dt, y.data(),
                                             error.data(), nullptr, nullptr, &system);
    if (status != GSL_SUCCESS) {
      state.SkipWithError(gsl_strerror(status));
      return;
    }
    ++since_restart;
    benchmark::DoNotOptimize(y.data());
  }
  report_particle_costs(state, c.plain->particles(), rhs.evaluations);
}

}  // namespace

void register_gsl_benchmarks(CaseLibrary& cases) {
  for (const auto case_name : kCases) register_case(cases, "gsl/rk4", case_name, step_gsl_rk4);
}

}  // namespace odeval::bench

// The core integrators, driven as the studies drive them: one virtual
// step() per iteration on the core ParticleSystem; symplectic Euler also in
// float on the cloths (a "-float" case), with the same code.

#include "measurement.hpp"
#include "registration.hpp"

#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_midpoint.hpp>

#include <array>
#include <memory>
#include <string>
#include <string_view>

namespace odeval::bench {

namespace {

constexpr std::array<std::string_view, 6> kExplicit = {
    "explicit-euler", "symplectic-euler", "symplectic-euler-x", "velocity-verlet", "rk4", "forest-ruth"};
constexpr std::array<std::string_view, 3> kImplicit = {"implicit-euler", "implicit-midpoint", "implicit-euler-linear"};

constexpr std::array<std::string_view, 7> kAllCases = {"cloth16", "cloth64",  "cloth256", "rope",
                                                       "nbody3",  "nbody100", "nbody1000"};
// The implicit methods' Newton steps (a linear solve each) take milliseconds
// to seconds at the larger sizes.
constexpr std::array<std::string_view, 4> kSmallCases = {"cloth16", "rope", "nbody3", "nbody100"};
// Against Odeint's symplectic steppers, which need position-only forces.
constexpr std::array<std::string_view, 3> kUndampedCases = {"cloth16-undamped", "cloth64-undamped",
                                                            "cloth256-undamped"};
constexpr std::array<std::string_view, 3> kUndampedIntegrators = {"symplectic-euler", "symplectic-euler-x", "rk4"};
// The explicit methods on the cloths' own GridSprings (the stencil kernel);
// the cases above keep the generic edge-list force.
constexpr std::array<std::string_view, 3> kGridCases = {"cloth16-grid", "cloth64-grid", "cloth256-grid"};
// Float beside double: one step of the cheapest method, whose cost is the
// force evaluation and one pass over the state. cloth16 for bench.smoke.
constexpr std::array<std::string_view, 6> kFloatCases = {"cloth16-float",  "cloth16-grid-float", "cloth64-float",
                                                         "cloth256-float", "cloth64-grid-float", "cloth256-grid-float"};
constexpr std::array<std::string_view, 1> kFloatIntegrators = {"symplectic-euler"};

// Case: BenchCase or FloatBenchCase; the integrator in the case's scalar.
template <class Case, class Method>
void step_core_integrator(benchmark::State& state, const Case& c, std::unique_ptr<Method> integrator) {
  using S = typename Method::Scalar;
  auto s = c.initial;
  std::int64_t since_restart = 0;
  try {
    for (auto _ : state) {
      if (since_restart == kStepsBetweenRestarts) {
        s = c.initial;  // same size: no allocation
        integrator->reset();
        since_restart = 0;
      }
      integrator->step(c.system, s, static_cast<S>(since_restart) * c.dt, c.dt);
      ++since_restart;
      benchmark::DoNotOptimize(s.data().data());
    }
  } catch (const StepFailure& e) {
    state.SkipWithError(e.what());
    return;
  }
  report_particle_costs(state, static_cast<std::size_t>(c.system.size()), integrator->force_evaluations());
}

void register_integrator(CaseLibrary& cases, std::string_view integrator, std::string_view case_name) {
  register_case(cases, "core/" + std::string(integrator), case_name,
                [integrator](benchmark::State& state, const BenchCase& c) {
                  step_core_integrator(state, c, make_integrator(integrator));
                });
}

// The Newton methods with a matrix evaluated at every step's start
// (NewtonOptions::reuse_matrix = false), beside the default that keeps it
// while it serves: what keeping it saves.
template <class Method>
void register_fresh_matrix(CaseLibrary& cases, std::string_view integrator, std::string_view case_name) {
  register_case(cases, "core/" + std::string(integrator) + "-fresh-matrix", case_name,
                [](benchmark::State& state, const BenchCase& c) {
                  NewtonOptions options;
                  options.reuse_matrix = false;
                  step_core_integrator(state, c, std::make_unique<Method>(options));
                });
}

void register_float_integrator(CaseLibrary& cases, std::string_view integrator, std::string_view case_name) {
  register_float_case(cases, "core/" + std::string(integrator), case_name,
                      [integrator](benchmark::State& state, const FloatBenchCase& c) {
                        step_core_integrator(state, c, resolve_integrator(integrator).make_float());
                      });
}

}  // namespace

void register_core_integrator_benchmarks(CaseLibrary& cases) {
  for (const auto c : kAllCases) {
    for (const auto i : kExplicit) register_integrator(cases, i, c);
  }
  for (const auto c : kGridCases) {
    for (const auto i : kExplicit) register_integrator(cases, i, c);
  }
  for (const auto c : kSmallCases) {
    for (const auto i : kImplicit) register_integrator(cases, i, c);
    register_fresh_matrix<ImplicitEuler>(cases, "implicit-euler", c);
    register_fresh_matrix<ImplicitMidpoint>(cases, "implicit-midpoint", c);
  }
  for (const auto c : kUndampedCases) {
    for (const auto i : kUndampedIntegrators) register_integrator(cases, i, c);
  }
  for (const auto c : kFloatCases) {
    for (const auto i : kFloatIntegrators) register_float_integrator(cases, i, c);
  }
}

}  // namespace odeval::bench

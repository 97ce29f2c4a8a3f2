// The core integrators, driven as the studies drive them: one virtual
// step() per iteration on the core ParticleSystem.

#include "measurement.hpp"
#include "registration.hpp"

#include <odeval/core/integrator_catalog.hpp>

#include <array>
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

void step_core_integrator(benchmark::State& state, const BenchCase& c, std::string_view name) {
  const auto integrator = make_integrator(name);
  State s = c.initial;
  std::int64_t since_restart = 0;
  try {
    for (auto _ : state) {
      if (since_restart == kStepsBetweenRestarts) {
        s = c.initial;  // same size: no allocation
        integrator->reset();
        since_restart = 0;
      }
      integrator->step(c.system, s, static_cast<Real>(since_restart) * c.dt, c.dt);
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
  register_case(
      cases, "core/" + std::string(integrator), case_name,
      [integrator](benchmark::State& state, const BenchCase& c) { step_core_integrator(state, c, integrator); });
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
  }
  for (const auto c : kUndampedCases) {
    for (const auto i : kUndampedIntegrators) register_integrator(cases, i, c);
  }
}

}  // namespace odeval::bench

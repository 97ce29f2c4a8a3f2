// The bare acceleration evaluation: the core's ParticleSystem::accelerations
// on every case, and the plain-array copy of the same force on the spring
// cases. What a step costs beyond these is the integrator's own work. The
// core's rows run in double and, on the cloths, in float too (a "-float"
// case: the same system by scalar_cast<float>), with the same code.

#include "measurement.hpp"
#include "registration.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::bench {

namespace {

constexpr std::array<std::string_view, 10> kCases = {
    "cloth16",          "cloth64",           "cloth256", "rope",     "cloth16-undamped",
    "cloth64-undamped", "cloth256-undamped", "nbody3",   "nbody100", "nbody1000"};
// The cloth's own GridSprings (the stencil kernel) beside the edge-list
// cases above: force/core/cloth64-grid against force/core/cloth64. Their
// raw loop is that of the edge-list case. -sse2: the kernel on the baseline
// instruction set, where the default takes AVX2.
constexpr std::array<std::string_view, 7> kGridCases = {
    "cloth16-grid",       "cloth64-grid",          "cloth256-grid",         "cloth64-grid-sse2",
    "cloth256-grid-sse2", "cloth64-grid-undamped", "cloth256-grid-undamped"};

// The spring force alone, edge list and stencil kernel, at the sizes the
// kernel's target names.
constexpr std::array<std::string_view, 6> kSpringCases = {"cloth64",       "cloth256",          "cloth64-grid",
                                                          "cloth256-grid", "cloth64-grid-sse2", "cloth256-grid-sse2"};

// Float beside double, edge list and stencil kernel (AVX2 and, -sse2, the
// baseline), at the sizes the kernel's target names; cloth16 for bench.smoke.
constexpr std::array<std::string_view, 8> kFloatCases = {
    "cloth16-float",      "cloth16-grid-float",  "cloth64-float",           "cloth256-float",
    "cloth64-grid-float", "cloth256-grid-float", "cloth64-grid-sse2-float", "cloth256-grid-sse2-float"};

// The stencil kernel's rows of springs at two more lengths, in both scalars:
// cloth65's rows of 64 and 65 springs (no tail of 8 lanes on three families
// of four, where cloth64's 63 leave one of 7) and cloth128's of 127 and 128
// (one tile, twice cloth64's row), for the cost per row beside the cost per spring.
constexpr std::array<std::string_view, 2> kRowLengthCases = {"cloth65-grid", "cloth128-grid"};
constexpr std::array<std::string_view, 2> kRowLengthFloatCases = {"cloth65-grid-float", "cloth128-grid-float"};

// Case: BenchCase or FloatBenchCase.
template <class Case>
void evaluate_core_force(benchmark::State& state, const Case& c) {
  using S = typename decltype(c.system)::Scalar;
  typename Shapes<S>::Matrix3X a(3, c.system.size());
  for (auto _ : state) {
    c.system.accelerations(0, c.initial.x(), c.initial.v(), a);
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  report_particle_costs(state, static_cast<std::size_t>(c.system.size()), state.iterations());
}

// The spring force alone (the system's first force) into a zeroed buffer:
// the edge loop against the stencil kernel without the gravity, the sum of
// the forces and the division by the masses that both cases share.
template <class Case>
void evaluate_core_springs(benchmark::State& state, const Case& c) {
  using S = typename decltype(c.system)::Scalar;
  const BasicForce<S>& springs = *c.system.forces().at(0);
  typename Shapes<S>::Matrix3X f(3, c.system.size());
  const BasicForceInput<S> in{0, c.initial.x(), c.initial.v(), c.system.masses()};
  for (auto _ : state) {
    f.setZero();
    springs.accumulate(in, f);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  report_particle_costs(state, static_cast<std::size_t>(c.system.size()), state.iterations());
}

// Damped on the damped cases; the elastic term only on the undamped ones
// (the force the undamped raw loop and Odeint's symplectic steppers take).
template <bool Damped>
void evaluate_plain_force(benchmark::State& state, const BenchCase& c) {
  const PlainSpringSystem& plain = *c.plain;
  std::vector<double> a(3 * plain.particles());
  for (auto _ : state) {
    plain_accelerations<Damped>(plain, c.initial.x().data(), c.initial.v().data(), a.data());
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  report_particle_costs(state, plain.particles(), state.iterations());
}

}  // namespace

void register_force_benchmarks(CaseLibrary& cases) {
  for (const auto case_name : kCases) {
    register_case(cases, "force/core", case_name, evaluate_core_force<BenchCase>);
    if (case_name.starts_with("nbody")) continue;
    register_case(cases, "force/raw", case_name,
                  case_name.ends_with("-undamped") ? evaluate_plain_force<false> : evaluate_plain_force<true>);
  }
  for (const auto case_name : kGridCases) {
    register_case(cases, "force/core", case_name, evaluate_core_force<BenchCase>);
  }
  for (const auto case_name : kSpringCases) {
    register_case(cases, "force/springs", case_name, evaluate_core_springs<BenchCase>);
  }
  for (const auto case_name : kRowLengthCases) {
    register_case(cases, "force/springs", case_name, evaluate_core_springs<BenchCase>);
  }
  for (const auto case_name : kRowLengthFloatCases) {
    register_float_case(cases, "force/springs", case_name, evaluate_core_springs<FloatBenchCase>);
  }
  for (const auto case_name : kFloatCases) {
    register_float_case(cases, "force/core", case_name, evaluate_core_force<FloatBenchCase>);
    register_float_case(cases, "force/springs", case_name, evaluate_core_springs<FloatBenchCase>);
  }
}

}  // namespace odeval::bench

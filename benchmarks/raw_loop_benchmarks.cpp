// The hand-written limit: the core's symplectic Euler (v += h a(x, v);
// x += h v) written out on plain arrays, with the spring loop inline and
// the gravity, inverse-mass scaling, both updates and the zeroing of the
// force buffer fused into one pass. Two forms:
//   raw/symplectic-euler/<case>          the damped spring loop (on the
//                                        undamped cloths it runs with nu = 0)
//   raw/symplectic-euler-elastic/<case>  the elastic term only: the undamped
//                                        raw loop, on the force Odeint is given

#include "measurement.hpp"
#include "plain_state.hpp"
#include "registration.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace odeval::bench {

namespace {

constexpr std::array<std::string_view, 7> kDampedLoopCases = {
    "cloth16", "cloth64", "cloth256", "rope", "cloth16-undamped", "cloth64-undamped", "cloth256-undamped"};
constexpr std::array<std::string_view, 3> kElasticLoopCases = {"cloth16-undamped", "cloth64-undamped",
                                                               "cloth256-undamped"};

template <bool Damped>
void step_raw_symplectic_euler(benchmark::State& state, const BenchCase& c) {
  const PlainSpringSystem& plain = *c.plain;
  const std::size_t n3 = 3 * plain.particles();
  const auto half = static_cast<std::ptrdiff_t>(n3);
  const std::vector<double> y0 = plain_state(c.initial);
  std::vector<double> x(y0.begin(), y0.begin() + half);
  std::vector<double> v(y0.begin() + half, y0.end());
  std::vector<double> f(n3, 0.0);  // zero at the start of every step
  // Gravity's force m g and the inverse mass per component, so that the
  // update is one contiguous loop the compiler vectorises; the arithmetic is
  // the core's, a = (f + m g) / m.
  std::vector<double> weight(n3);
  std::vector<double> inverse_mass(n3);
  for (std::size_t k = 0; k < n3; ++k) {
    weight[k] = plain.mass[k / 3] * plain.gravity[k % 3];
    inverse_mass[k] = plain.inverse_mass[k / 3];
  }
  const double h = c.dt;
  std::int64_t since_restart = 0;
  for (auto _ : state) {
    if (since_restart == kStepsBetweenRestarts) {
      std::copy(y0.begin(), y0.begin() + half, x.begin());
      std::copy(y0.begin() + half, y0.end(), v.begin());
      since_restart = 0;
    }
    add_spring_forces<Damped>(plain, x.data(), v.data(), f.data());
    for (std::size_t k = 0; k < n3; ++k) {
      v[k] += h * ((f[k] + weight[k]) * inverse_mass[k]);
      x[k] += h * v[k];
      f[k] = 0;
    }
    ++since_restart;
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  report_particle_costs(state, plain.particles(), state.iterations());
}

}  // namespace

void register_raw_loop_benchmarks(CaseLibrary& cases) {
  for (const auto case_name : kDampedLoopCases) {
    register_case(cases, "raw/symplectic-euler", case_name, step_raw_symplectic_euler<true>);
  }
  for (const auto case_name : kElasticLoopCases) {
    register_case(cases, "raw/symplectic-euler-elastic", case_name, step_raw_symplectic_euler<false>);
  }
}

}  // namespace odeval::bench

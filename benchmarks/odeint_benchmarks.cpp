// Boost.Odeint on the plain copy of the same force, state in std::vector
// (Odeint's default range algebra):
//   odeint/symplectic_euler/<undamped cloth>  position-only force, as Odeint's
//     symplectic steppers require; its update is q += h p, then p += h f(q)
//     (position first: the core's symplectic-euler-x, same cost per step)
//   odeint/runge_kutta4/<cloth>               the damped first-order system

#include "measurement.hpp"
#include "plain_state.hpp"
#include "registration.hpp"

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/symplectic_euler.hpp>

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace odeval::bench {

namespace {

using Vector = std::vector<double>;

constexpr std::array<std::string_view, 3> kUndampedCases = {"cloth16-undamped", "cloth64-undamped",
                                                            "cloth256-undamped"};
constexpr std::array<std::string_view, 3> kDampedCases = {"cloth16", "cloth64", "cloth256"};

void step_odeint_symplectic_euler(benchmark::State& state, const BenchCase& c) {
  const PlainSpringSystem& plain = *c.plain;
  const auto n3 = static_cast<std::ptrdiff_t>(3 * plain.particles());
  const Vector y0 = plain_state(c.initial);
  std::pair<Vector, Vector> qp{Vector(y0.begin(), y0.begin() + n3), Vector(y0.begin() + n3, y0.end())};
  std::uint64_t evaluations = 0;
  // dp/dt = a(q): unit "mass" in Odeint's terms, p is the velocity.
  const auto acceleration = [&plain, &evaluations](const Vector& q, Vector& dpdt) {
    ++evaluations;
    plain_accelerations<false>(plain, q.data(), nullptr, dpdt.data());
  };
  boost::numeric::odeint::symplectic_euler<Vector> stepper;
  std::int64_t since_restart = 0;
  for (auto _ : state) {
    if (since_restart == kStepsBetweenRestarts) {
      std::copy(y0.begin(), y0.begin() + n3, qp.first.begin());
      std::copy(y0.begin() + n3, y0.end(), qp.second.begin());
      since_restart = 0;
    }
    stepper.do_step(acceleration, qp, static_cast<double>(since_restart) * c.dt, c.dt);
    ++since_restart;
    benchmark::DoNotOptimize(qp.first.data());
  }
  report_particle_costs(state, plain.particles(), evaluations);
}

void step_odeint_rk4(benchmark::State& state, const BenchCase& c) {
  const PlainSpringSystem& plain = *c.plain;
  const Vector y0 = plain_state(c.initial);
  Vector y = y0;
  std::uint64_t evaluations = 0;
  const auto derivative = [&plain, &evaluations](const Vector& yy, Vector& dydt, double /*t*/) {
    ++evaluations;
    plain_derivative(plain, yy.data(), dydt.data());
  };
  boost::numeric::odeint::runge_kutta4<Vector> stepper;
  std::int64_t since_restart = 0;
  for (auto _ : state) {
    if (since_restart == kStepsBetweenRestarts) {
      std::copy(y0.begin(), y0.end(), y.begin());
      since_restart = 0;
    }
    stepper.do_step(derivative, y, static_cast<double>(since_restart) * c.dt, c.dt);
    ++since_restart;
    benchmark::DoNotOptimize(y.data());
  }
  report_particle_costs(state, plain.particles(), evaluations);
}

}  // namespace

void register_odeint_benchmarks(CaseLibrary& cases) {
  for (const auto case_name : kUndampedCases) {
    register_case(cases, "odeint/symplectic_euler", case_name, step_odeint_symplectic_euler);
  }
  for (const auto case_name : kDampedCases) register_case(cases, "odeint/runge_kutta4", case_name, step_odeint_rk4);
}

}  // namespace odeval::bench

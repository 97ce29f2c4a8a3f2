#pragma once
// Problems with closed forms and the error metric of docs/metrics.md, for
// the reference tests.

#include <odeval/reference/closed_forms.hpp>
#include <odeval/reference/reference.hpp>

#include "support/systems.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace odeval::testing {

inline constexpr Real kPi = std::numbers::pi_v<Real>;

// A problem with its exact solution and its scales.
struct ExactProblem {
  ParticleSystem system;
  State initial;
  std::function<State(Real)> exact;
  Real span;  // the integration span from t = 0
  Real L;     // length scale
  Real V;     // velocity scale
};

// `count` output times t_k = span * k / count, k = 1..count. With a prime
// count the samples do not repeat the same phases of a periodic solution.
inline std::vector<Real> output_times(Real span, int count = 211) {
  std::vector<Real> t(static_cast<std::size_t>(count));
  for (int k = 1; k <= count; ++k) t[static_cast<std::size_t>(k - 1)] = span * k / count;
  return t;
}

struct ScaledErrors {
  Real position = 0;
  Real velocity = 0;
};

// max over output times of max over particles |x - x_ref| / L (and v with V).
inline ScaledErrors max_scaled_error(const ReferenceSolution& solution, const std::function<State(Real)>& exact, Real L,
                                     Real V) {
  ScaledErrors e;
  for (std::size_t k = 0; k < solution.times.size(); ++k) {
    const State ref = exact(solution.times[k]);
    const State& s = solution.states[k];
    e.position = std::max(e.position, (s.x() - ref.x()).colwise().norm().maxCoeff() / L);
    e.velocity = std::max(e.velocity, (s.v() - ref.v()).colwise().norm().maxCoeff() / V);
  }
  return e;
}

inline ScaledErrors max_scaled_difference(const ReferenceSolution& a, const ReferenceSolution& b, Real L, Real V) {
  ScaledErrors e;
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    e.position = std::max(e.position, (a.states[k].x() - b.states[k].x()).colwise().norm().maxCoeff() / L);
    e.velocity = std::max(e.velocity, (a.states[k].v() - b.states[k].v()).colwise().norm().maxCoeff() / V);
  }
  return e;
}

// Particle 0 pinned at the origin, particle 1 (mass m) on a spring (k, rest
// length `rest`, damping c) along x: m xi'' + c xi' + k xi = 0 for the
// displacement xi from rest. Span: `periods` undamped periods 2 pi / w0.
inline ExactProblem spring_oscillator(Real k, Real m, Real c, Real xi0, Real v0, Real periods) {
  const Real rest = 3;  // > the amplitude: the spring never passes through zero length
  Oscillator o = oscillator(k, m, rest, xi0, v0, c);
  const closed_form::Oscillator1D exact{k, m, c, xi0, v0};
  const Real w0 = std::sqrt(k / m);
  const Real amplitude = std::hypot(xi0, v0 / w0);
  auto solution = [exact, rest](Real t) {
    State s(2);
    const auto [xi, v] = exact.at(t);
    s.x().col(1) = Vec3(rest + xi, 0, 0);
    s.v().col(1) = Vec3(v, 0, 0);
    return s;
  };
  return {std::move(o.system), std::move(o.state), solution, periods * 2 * kPi / w0, amplitude, w0 * amplitude};
}

// One body of mass m under gravity g with linear drag c.
inline ExactProblem projectile(const Vec3& g, Real m, Real c, const Vec3& x0, const Vec3& v0, Real span, Real L,
                               Real V) {
  VectorX mass(1);
  mass << m;
  ParticleSystem system(mass);
  system.add(std::make_shared<UniformGravity>(g));
  if (c > 0) system.add(std::make_shared<LinearDrag>(c));
  State s(1);
  s.x().col(0) = x0;
  s.v().col(0) = v0;
  const closed_form::Projectile exact{g, m, c, x0, v0};
  auto solution = [exact](Real t) {
    State out(1);
    const auto [x, v] = exact.at(t);
    out.x().col(0) = x;
    out.v().col(0) = v;
    return out;
  };
  return {std::move(system), std::move(s), solution, span, L, V};
}

// Two bodies of mass 1/2, G = 1, barycentric, started at pericentre of an
// orbit of eccentricity e and semi-major axis 1 (period 2 pi): relative
// q = (1 - e, 0, 0), v = (0, sqrt((1 + e) / (1 - e)), 0). L = V = 1.
inline ExactProblem kepler(Real e, Real periods) {
  VectorX mass(2);
  mass << 0.5, 0.5;
  ParticleSystem system(mass);
  system.add(std::make_shared<Gravitation>(1.0));
  const Vec3 q0(1 - e, 0, 0);
  const Vec3 v0(0, std::sqrt((1 + e) / (1 - e)), 0);
  State s(2);
  s.x().col(0) = -q0 / 2;
  s.x().col(1) = q0 / 2;
  s.v().col(0) = -v0 / 2;
  s.v().col(1) = v0 / 2;
  const closed_form::KeplerOrbit exact{1.0, q0, v0};
  auto solution = [exact](Real t) {
    State out(2);
    const auto [q, v] = exact.at(t);
    out.x().col(0) = -q / 2;
    out.x().col(1) = q / 2;
    out.v().col(0) = -v / 2;
    out.v().col(1) = v / 2;
    return out;
  };
  return {std::move(system), std::move(s), solution, periods * 2 * kPi, 1, 1};
}

inline ScaledErrors solve_and_measure(const std::string& reference, const ExactProblem& p, int outputs = 211,
                                      ReferenceOptions options = {}) {
  options.length_scale = p.L;
  options.velocity_scale = p.V;
  const auto solver = make_reference(reference, options);
  const std::vector<Real> times = output_times(p.span, outputs);
  const ReferenceSolution solution = solver->solve(p.system, p.initial, 0, times);
  return max_scaled_error(solution, p.exact, p.L, p.V);
}

}  // namespace odeval::testing

#include <odeval/problems/closed_form.hpp>

#include <variant>

namespace odeval {

namespace {

// Writes the closed form's particles into `s` (a copy of the initial state).
void place(const OscillatorMapping& m, const VectorX& /*mass*/, Real tau, State& s) {
  const auto [xi, rate] = m.oscillator.at(tau);
  s.x().col(m.particle) = m.equilibrium + xi * m.direction;
  s.v().col(m.particle) = rate * m.direction;
}

void place(const ProjectileMapping& m, const VectorX& /*mass*/, Real tau, State& s) {
  const auto [x, v] = m.projectile.at(tau);
  s.x().col(m.particle) = x;
  s.v().col(m.particle) = v;
}

void place(const KeplerMapping& m, const VectorX& mass, Real tau, State& s) {
  const auto [q, w] = m.orbit.at(tau);
  const Real m1 = mass[m.first];
  const Real m2 = mass[m.second];
  const Real total = m1 + m2;
  const Vec3 c = m.centre + tau * m.centre_velocity;
  s.x().col(m.first) = c - (m2 / total) * q;
  s.x().col(m.second) = c + (m1 / total) * q;
  s.v().col(m.first) = m.centre_velocity - (m2 / total) * w;
  s.v().col(m.second) = m.centre_velocity + (m1 / total) * w;
}

// One overload per alternative: a closed form added to the variant without
// a kind does not compile.
std::string_view kind_of(const OscillatorMapping&) { return "oscillator"; }
std::string_view kind_of(const ProjectileMapping&) { return "projectile"; }
std::string_view kind_of(const KeplerMapping&) { return "kepler"; }

}  // namespace

std::string_view closed_form_kind(const ClosedForm& form) {
  return std::visit([](const auto& m) { return kind_of(m); }, form);
}

ExactSolution make_exact_solution(const ClosedForm& form, const ParticleSystem& system, const State& initial, Real t0) {
  // The callable needs only the masses: it keeps a copy of them, not the forces.
  return [form, mass = VectorX(system.masses()), initial, t0](Real t) {
    State s = initial;
    std::visit([&](const auto& m) { place(m, mass, t - t0, s); }, form);
    return s;
  };
}

}  // namespace odeval

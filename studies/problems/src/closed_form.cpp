#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/closed_form.hpp>

#include <variant>

namespace odeval {

namespace {

// Writes the closed form's particles into `s` (a copy of the initial
// state), in scalar S: every parameter converted from its double.
template <class S>
void place(const OscillatorMapping& m, const typename Shapes<S>::VectorX& /*mass*/, S tau, BasicState<S>& s) {
  const auto [xi, rate] = closed_form::scalar_cast<S>(m.oscillator).at(tau);
  s.x().col(m.particle) = m.equilibrium.cast<S>() + xi * m.direction.cast<S>();
  s.v().col(m.particle) = rate * m.direction.cast<S>();
}

template <class S>
void place(const DrivenOscillatorMapping& m, const typename Shapes<S>::VectorX& /*mass*/, S tau, BasicState<S>& s) {
  const auto [xi, rate] = closed_form::scalar_cast<S>(m.oscillator).at(tau);
  s.x().col(m.particle) = m.equilibrium.cast<S>() + xi * m.direction.cast<S>();
  s.v().col(m.particle) = rate * m.direction.cast<S>();
}

template <class S>
void place(const ProjectileMapping& m, const typename Shapes<S>::VectorX& /*mass*/, S tau, BasicState<S>& s) {
  const auto [x, v] = closed_form::scalar_cast<S>(m.projectile).at(tau);
  s.x().col(m.particle) = x;
  s.v().col(m.particle) = v;
}

template <class S>
void place(const KeplerMapping& m, const typename Shapes<S>::VectorX& mass, S tau, BasicState<S>& s) {
  const auto [q, w] = closed_form::scalar_cast<S>(m.orbit).at(tau);
  const S m1 = mass[m.first];
  const S m2 = mass[m.second];
  const S total = m1 + m2;
  const typename Shapes<S>::Vec3 centre_velocity = m.centre_velocity.cast<S>();
  const typename Shapes<S>::Vec3 c = m.centre.cast<S>() + tau * centre_velocity;
  s.x().col(m.first) = c - (m2 / total) * q;
  s.x().col(m.second) = c + (m1 / total) * q;
  s.v().col(m.first) = centre_velocity - (m2 / total) * w;
  s.v().col(m.second) = centre_velocity + (m1 / total) * w;
}

// One overload per alternative: a closed form added to the variant without
// a kind does not compile.
std::string_view kind_of(const OscillatorMapping&) { return "oscillator"; }
std::string_view kind_of(const DrivenOscillatorMapping&) { return "driven-oscillator"; }
std::string_view kind_of(const ProjectileMapping&) { return "projectile"; }
std::string_view kind_of(const KeplerMapping&) { return "kepler"; }

}  // namespace

std::string_view closed_form_kind(const ClosedForm& form) {
  return std::visit([](const auto& m) { return kind_of(m); }, form);
}

template <class S>
BasicExactSolution<S> make_exact_solution(const ClosedForm& form, const ParticleSystem& system, const State& initial,
                                          Real t0) {
  // The callable needs only the masses: it keeps a copy of them, not the forces.
  struct Exact {
    ClosedForm form;
    typename Shapes<S>::VectorX mass;
    BasicState<S> initial;
    S t0;
    BasicState<S> operator()(S t) const {
      BasicState<S> s = initial;
      std::visit([&](const auto& m) { place<S>(m, mass, t - t0, s); }, form);
      return s;
    }
  };
  return Exact{form, system.masses().cast<S>(), scalar_cast<S>(initial), S(t0)};
}

template BasicExactSolution<double> make_exact_solution<double>(const ClosedForm&, const ParticleSystem&, const State&,
                                                                Real);
template BasicExactSolution<long double> make_exact_solution<long double>(const ClosedForm&, const ParticleSystem&,
                                                                          const State&, Real);

}  // namespace odeval

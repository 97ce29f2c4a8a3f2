#pragma once
// A problem's closed-form solution as data: which closed form of
// odeval::closed_form, its parameters, and how its coordinates map onto the
// particles. Kept as data (not only as a callable) so that a scene file can
// record it and an exported problem keeps its reference.

#include <odeval/core/particle_system.hpp>
#include <odeval/reference/closed_forms.hpp>
#include <odeval/reference/reference.hpp>

#include <functional>
#include <string_view>
#include <variant>

namespace odeval {

// One particle moving on a line: x_p(t) = equilibrium + xi(t) direction,
// v_p(t) = xi'(t) direction, with (xi, xi') from the 1-D oscillator.
struct OscillatorMapping {
  closed_form::Oscillator1D oscillator;
  Index particle = 0;
  Vec3 equilibrium = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // unit vector
};

// One particle on a line under a spring and a drive: the same placement as
// OscillatorMapping, with the driven oscillator. The drive's phase is the
// one at t0 (W t0 + phi for a force F cos(W t + phi)).
struct DrivenOscillatorMapping {
  closed_form::DrivenOscillator1D oscillator;
  Index particle = 0;
  Vec3 equilibrium = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // unit vector
};

// One particle under uniform gravity and linear drag.
struct ProjectileMapping {
  closed_form::Projectile projectile;
  Index particle = 0;
};

// Two bodies whose relative position q = x_second - x_first follows the
// Kepler orbit; their centre of mass moves uniformly:
//   x_first = c(t) - m_second / M q,  x_second = c(t) + m_first / M q,
//   c(t) = centre + centre_velocity (t - t0).
struct KeplerMapping {
  closed_form::KeplerOrbit orbit;
  Index first = 0;
  Index second = 1;
  Vec3 centre = Vec3::Zero();
  Vec3 centre_velocity = Vec3::Zero();
};

using ClosedForm = std::variant<OscillatorMapping, DrivenOscillatorMapping, ProjectileMapping, KeplerMapping>;

// "oscillator", "driven-oscillator", "projectile" or "kepler": the scene
// file's closed_form kind.
[[nodiscard]] std::string_view closed_form_kind(const ClosedForm& form);

// The exact state at t: the closed form at t - t0 for the particles it
// covers; every other particle keeps its initial state (they are pinned).
// The masses come from `system`; `initial` is copied into the callable.
// In scalar S (double or long double), every parameter, mass and initial
// coordinate converted from its double.
template <class S>
using BasicExactSolution = std::function<BasicState<S>(S t)>;

template <class S = Real>
[[nodiscard]] BasicExactSolution<S> make_exact_solution(const ClosedForm& form, const ParticleSystem& system,
                                                        const State& initial, Real t0);

}  // namespace odeval

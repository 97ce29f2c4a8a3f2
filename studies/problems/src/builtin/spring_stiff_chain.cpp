#include <odeval/core/forces/springs.hpp>
#include <odeval/problems/stiffness_spectrum.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

namespace {

constexpr Index kSprings = 7;  // k = 10^6, 10^5, ..., 10^0 N/m from the anchor
constexpr Real kMass = 1;      // kg, every particle
constexpr Real kRest = 1;      // m, every spring
// Every spring starts stretched by kAmplitude / sqrt(k), holding the same
// energy kAmplitude^2 / 2 = 5 mJ: every mode is excited (the modes are
// localised, one per spring, since neighbouring stiffnesses differ tenfold),
// each with a velocity amplitude about kAmplitude / sqrt(m) = 0.1 m/s.
constexpr Real kAmplitude = 0.1;  // m sqrt(N/m)

}  // namespace

// A line of unit masses along x, pinned at the stiff end, on undamped springs
// whose stiffness falls tenfold from one to the next: frequencies from about
// 0.95 rad/s (the free end) to 1054 rad/s (next to the anchor), all excited.
// The motion stays on the x axis, where springs are exactly linear (f = k (r
// - l) along the line), so w_max and the stability limits are those of a
// linear system. Stiffest at the anchor rather than at the free end: the
// slowest mode is then the last mass on the 1 N/m spring (w ~ 0.95) rather
// than the whole chain on it (w ~ 0.38), which keeps the time scale, and the
// drift and stability spans with it, 2.6 times shorter.
Problem spring_stiff_chain(const ProblemOptions& /*options*/) {
  constexpr Index n = kSprings + 1;
  std::vector<bool> pinned(n, false);
  pinned[0] = true;
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(n, kMass), pinned);
  p.initial = State(n);
  std::vector<Spring> springs;
  Real x = 0;
  for (Index i = 0; i < kSprings; ++i) {
    const Real k = std::pow(Real{10}, static_cast<Real>(kSprings - 1 - i));
    x += kRest + kAmplitude / std::sqrt(k);
    p.initial.x().col(i + 1) = Vec3(x, 0, 0);
    springs.push_back({i, i + 1, k, kRest, 0});
  }
  p.system.add(std::make_shared<SpringNetwork>(std::move(springs), n));
  p.conserves_energy = true;  // no damping, and the anchor takes momentum

  const Real w_max = largest_frequency(p.system, p.initial, p.t0);
  // L: the softest spring's stretch (the largest amplitude); V: every
  // mode's velocity amplitude; T: the period of the free end's mass on the
  // softest spring (the slowest motion); E_s: the oscillation energy (spring
  // potential has a natural zero at rest length).
  const Real k_min = 1;
  p.scales.length = kAmplitude / std::sqrt(k_min);
  p.scales.velocity = kAmplitude / std::sqrt(kMass);
  p.scales.time = 2 * std::numbers::pi * std::sqrt(kMass / k_min);
  p.scales.energy = p.system.energy(p.initial);
  p.scales.momentum = kMass * static_cast<Real>(kSprings) * p.scales.velocity;
  p.scales.angular_momentum = p.scales.momentum * p.scales.length;
  // The convergence span is short in the slow time scale on purpose. A
  // first-order method's asymptotic range on an undamped stiff system needs
  // h w_max^2 t_end << 1, not only h w_max << 1: explicit (and backward)
  // Euler change the fast modes' amplitude by h w^2 t / 2, and the symplectic
  // Eulers' O(h) error is swamped by the second-order phase error h^2 w^3 t
  // until h w_max ~ 1 / (w_max t_end). Over 1.37 slow periods (9000 rad of
  // the fastest mode) that would take ~1e8 steps a level; over 0.0137 slow
  // periods (14 periods of the fastest mode, 1/73 of the slowest: the
  // middle modes, 3 to 330 rad/s, move through 0.3 to 29 rad), sampled 10
  // times, 10 levels from h w_max <= 0.3 down to 5.5e-4 put the 4 finest
  // at h w_max^2 t_end <= 0.4, for 3.3e5 steps a method.
  p.run.output_interval = Real{0.00137} * p.scales.time;
  p.run.t_end = 10 * p.run.output_interval;
  p.run.dt_max = std::ldexp(p.run.output_interval, -halvings_for(p.run.output_interval, w_max, 0.3));
  p.run.levels = 10;
  // Drift over 3 slow periods (3000 of the fastest) at the coarsest ladder step.
  p.run.drift_t_end = 3 * p.scales.time;
  p.run.drift_dt = p.run.dt_max;
  p.stiffness = Stiffness::stiff;
  p.max_frequency = w_max;
  return p;
}

}  // namespace odeval::builtin

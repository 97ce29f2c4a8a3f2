#include <odeval/problems/stiffness_spectrum.hpp>

#include "builtin.hpp"

#include <cmath>

namespace odeval::builtin {

namespace {

// Fixed, not options.cloth_size: w_max grows with n (the particle mass falls
// as 1/n^2), so the stiffness ratio and the ladder below would change with
// it. 12 x 12 = 144 particles, 506 springs: above the 100 particles up to
// which CVODE BDF (the stiff problems' reference) factors a dense Newton
// matrix; at 10 x 10 its dense LU made the reference 20 times slower than
// sparse KLU at 12 x 12.
constexpr int kSize = 12;
// 2000 times the cloth's 50 N/m: w_max = 2.79 sqrt(k / m) = 14988 rad/s
// (computed), so symplectic Euler's limit 2 / w_max = 1.33e-4 s is the frame
// time / 125, past the frame time / 100 the problem is meant to show.
constexpr Real kStiffness = 1e5;  // N/m, structural and shear
// The damping ratio of the fastest mode, nu w_max / (2 k) (springs at rest
// damp each mode in proportion to its stiffness), 0.05 as in the cloth's
// comment; the cloth's own 0.02 N s/m would leave it at 1.5e-3, an undamped
// problem in effect.
constexpr Real kDamping = 0.67;        // N s/m
constexpr Real kFrame = Real{1} / 60;  // s, the frame time of an animation
constexpr int kFrames = 6;             // convergence span (0.1 s): outputs at every frame
// "Stable range" of the explicit methods for the ladder: h w_max <= 1.5 is
// inside forest-ruth's 1.5735 (the narrowest), Verlet's and the symplectic
// Eulers' 2 and rk4's 2.83. Explicit Euler has no such range here.
constexpr Real kExplicitStable = 1.5;
constexpr int kStableLevels = 4;  // ladder levels inside it: enough for a 4-point fit

}  // namespace

// The cloth with stiff springs: what animation codes get when they raise the
// stiffness until the cloth stops stretching. Explicit steps must then be far
// shorter than a frame, while implicit methods take the frame time itself.
Problem cloth_stiff(const ProblemOptions& /*options*/) {
  Problem p = cloth_grid({kStiffness, 0, kDamping}, kSize, false);
  const Real free_mass = p.system.masses()[0] * static_cast<Real>(p.system.size() - 2);
  // The cloth's scales (L = side, T = the pendulum period 2 pi sqrt(L / g)),
  // then a run of its own: the ladder set there would start at h w_max <= 0.25.
  set_swinging_network_scales(p, free_mass, kClothSide, 5, 0.25, 5);
  const Real w_max = largest_frequency(p.system, p.initial, p.t0);
  p.max_frequency = w_max;
  // The ladder starts at the frame time, where every explicit method
  // diverges (a result: diverged rows), and halves until kStableLevels levels
  // are inside their stable range. Powers of two of the frame time divide
  // it exactly.
  p.run.output_interval = kFrame;
  p.run.t_end = kFrames * kFrame;
  p.run.dt_max = kFrame;
  p.run.levels = halvings_for(kFrame, w_max, kExplicitStable) + kStableLevels;
  // Drift at the frame time (the step the implicit methods are for) over 2
  // swing periods. Not longer: a reference resolves the stiff modes, which
  // the swing keeps exciting, at ~1e5 steps per simulated second (CVODE BDF
  // at 1e-14: ~50 s of compute per simulated second; GSL rk8pd at 1e-13,
  // held there by its stability limit: ~10 s).
  p.run.drift_dt = kFrame;
  p.run.drift_t_end = 2 * p.scales.time;
  // The position error over the drift span would need a reference to follow
  // the 15000 rad/s modes for 4 s (rk8pd: 40 s; CVODE BDF: minutes); the
  // drift run reports the energy budget, and the convergence study the
  // position error over 0.1 s.
  p.run.drift_position_error = false;
  return p;
}

}  // namespace odeval::builtin

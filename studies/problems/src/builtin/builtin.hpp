#pragma once
// The factories of the built-in problems (one file each) and the helpers
// they share. Names and descriptions are set by the catalog.

#include <odeval/problems/catalog.hpp>

namespace odeval::builtin {

Problem spring(const ProblemOptions&);
Problem spring_damped_under(const ProblemOptions&);
Problem spring_damped_critical(const ProblemOptions&);
Problem spring_damped_over(const ProblemOptions&);
Problem spring_driven(const ProblemOptions&);
Problem spring_driven_damped(const ProblemOptions&);
Problem spring_pair(const ProblemOptions&);
Problem rope(const ProblemOptions&);
Problem cloth(const ProblemOptions&);
Problem cloth_stiff(const ProblemOptions&);
Problem free_fall(const ProblemOptions&);
Problem projectile_drag(const ProblemOptions&);
Problem kepler_circular(const ProblemOptions&);
Problem kepler_eccentric(const ProblemOptions&);
Problem figure_eight(const ProblemOptions&);
Problem outer_solar_system(const ProblemOptions&);
Problem spring_stiff_chain(const ProblemOptions&);

// Run settings for a problem with period (or time scale) T:
//   output_interval = 0.137 T, t_end = 10 output intervals = 1.37 T (not
//   commensurate with T, docs/metrics.md), dt_max = output_interval / 2^j
//   (so every ladder dt divides the output interval exactly in binary
//   floating point), 8 levels, drift over 300 T with step drift_dt.
RunSettings periodic_run(Real period, int j, Real drift_dt);

// The smallest j >= 0 such that (output_interval / 2^j) * frequency <= h_w.
int halvings_for(Real output_interval, Real frequency, Real h_w);

// Scales and run settings of a spring network swinging down under gravity
// (rope, cloth), with `free_mass` the mass that moves and `length` its size:
// L = length, V = sqrt(g L), T = 2 pi sqrt(L / g) (a pendulum of that
// length), E_s = M g L, P_s = M V, L_s = M V L. Outputs every T / 40, over
// `outputs` intervals; the ladder starts at h w_max <= `h_w` (w_max: the
// computed frequency bound, which makes the problem stiff) with `levels`
// levels; drift over 2 T at h w_max = 0.3.
void set_swinging_network_scales(Problem& p, Real free_mass, Real length, int outputs, Real h_w, int levels);

// The cloth of `cloth` and `cloth-stiff`: an n x n grid of side kClothSide
// and total mass kClothMass, laid flat in the x-z plane and pinned at the two
// corners of its z = 0 edge, with structural and shear springs (and bending
// springs (i, i+2) when `bending`) at rest length, gravity, released at rest.
// Throws std::invalid_argument unless 2 <= n <= 1000. Scales, run settings
// and stiffness are left to the caller.
inline constexpr Real kClothSide = 1;    // m
inline constexpr Real kClothMass = 0.5;  // kg
struct ClothSprings {
  Real stiffness;       // N/m, structural and shear
  Real bend_stiffness;  // N/m
  Real damping;         // N s/m, every spring
};
Problem cloth_grid(const ClothSprings& springs, int n, bool bending);

// Sets problem.closed_form and problem.exact from `form`.
void attach_closed_form(Problem& problem, const ClosedForm& form);

// A mass on a spring (k = 1, rest length 10) to a pinned anchor at the origin,
// started at displacement 0.3 with velocity 0.4 along x (amplitude 0.5,
// w0 = 1), with damping c; closed form by Oscillator1D.
Problem spring_on_anchor(Real damping);

// The same spring driven by F cos(W t + phi) along x on the mass (F = 0.3,
// W = 1.7 w0, phi = 0.25): the scales and convergence settings of
// spring_on_anchor, drift over 30 periods at h w0 = 0.01; closed form by
// DrivenOscillator1D (the transient plus the steady state).
Problem driven_spring_on_anchor(Real damping);

// Two bodies of mass 1/2 (G = 1) in the barycentric frame whose relative
// orbit has eccentricity e, semi-major axis 1, period 2 pi, started at
// pericentre; closed form by KeplerOrbit.
Problem two_body(Real eccentricity);

}  // namespace odeval::builtin

#pragma once
// A problem: a particle system with its initial state, its scales
// (docs/metrics.md), its default run settings and, where one exists, its
// closed-form solution.

#include <odeval/core/particle_system.hpp>
#include <odeval/problems/closed_form.hpp>
#include <odeval/reference/reference.hpp>

#include <optional>
#include <string>

namespace odeval {

// The units in which every error is measured (docs/metrics.md).
struct Scales {
  Real length = 1;            // L
  Real velocity = 1;          // V
  Real time = 1;              // T: the period, or a time scale
  Real energy = 1;            // E_s: never |E0| where the zero of potential is arbitrary
  Real momentum = 1;          // P_s = M V
  Real angular_momentum = 1;  // L_s = M V L
};

// Default run settings.
struct RunSettings {
  Real t_end = 1;            // span of a convergence run, from t0
  Real output_interval = 1;  // outputs at t0 + k * interval; every ladder dt divides it
  Real dt_max = 0.125;       // coarsest dt of the ladder: output_interval / 8 divides it exactly (0.1 does not)
  int levels = 8;            // ladder dt_max / 2^k, k = 0..levels-1
  Real drift_t_end = 100;    // span of an energy-drift run
  Real drift_dt = 0.01;      // dt of the energy-drift run
  // Whether the drift run also measures the position error against a
  // reference. Off where that reference costs tens of seconds (a stiff cloth
  // over seconds: any reference must follow its fastest modes throughout).
  bool drift_position_error = true;
};

enum class Stiffness { nonstiff, stiff };

struct Problem {
  std::string name;
  std::string description;
  ParticleSystem system;
  State initial;
  Real t0 = 0;
  Scales scales;
  RunSettings run;
  Stiffness stiffness = Stiffness::nonstiff;
  // Invariants the exact flow conserves.
  bool conserves_energy = false;  // no damping or drag
  bool conserves_momentum = false;
  bool conserves_angular_momentum = false;
  // The largest angular frequency of the linearised motion, where known
  // (springs): the stability limits of docs/gates.md are h w < c.
  std::optional<Real> max_frequency;
  ExactSolution exact;  // empty when there is no closed form
  // The closed form behind `exact` as data, so that a scene can record it.
  std::optional<ClosedForm> closed_form;
};

}  // namespace odeval

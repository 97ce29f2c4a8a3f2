#include <odeval/core/forces/driven.hpp>
#include <odeval/core/forces/springs.hpp>

#include "builtin.hpp"

#include <cmath>
#include <numbers>

namespace odeval::builtin {

Problem driven_spring_on_anchor(Real damping) {
  // The spring of spring_on_anchor, with its state, scales and run settings.
  Problem p = spring_on_anchor(damping);
  constexpr Real k = 1;
  constexpr Real m = 1;
  constexpr Real rest = 10;
  constexpr Real xi0 = 0.3;
  constexpr Real v0 = 0.4;
  // W / w0 = 1.7: off resonance (steady amplitude F / |k - m W^2| = 0.159,
  // a third of the free motion's), and not a ratio of small integers with
  // the natural frequency, so the motion never repeats within a drift run.
  constexpr Real F = 0.3;
  constexpr Real W = 1.7;
  constexpr Real phi = 0.25;
  p.system.add(std::make_shared<DrivenForce>(std::vector<Index>{1}, Vec3(F, 0, 0), W, phi, 2));
  // The drive does work, and it is an external force not central about the
  // anchor: neither energy nor angular momentum is conserved.
  p.conserves_energy = false;
  p.conserves_momentum = false;
  p.conserves_angular_momentum = false;
  // Drift over 30 periods at h w0 = 0.01, not the spring's 300 at 0.1: under
  // a drive the first-order methods' energy budget drifts secularly (their
  // velocity is half a step off the time the drive's power is booked at), by
  // the order of 0.1 h w0 of the energy scale per unit of time: at
  // h w0 = 0.1 symplectic Euler's passes half the energy scale by t = 45,
  // which the drift study takes for a divergence.
  p.run.drift_dt = Real{0.01};
  p.run.drift_t_end = p.t0 + 30 * p.scales.time;
  attach_closed_form(p, DrivenOscillatorMapping{closed_form::DrivenOscillator1D{k, m, damping, F, W, phi, xi0, v0}, 1,
                                                Vec3(rest, 0, 0), Vec3::UnitX()});
  return p;
}

}  // namespace odeval::builtin

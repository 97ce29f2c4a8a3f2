#pragma once
// Stopping a study on request (RunControl::stop: the command line's Ctrl-C).
// The runners check the token between cases, at every step of a fixed-step
// run and (through ReferenceOptions::stop) at every reference RHS
// evaluation, and end with Interrupted: a stopped run has no result to show.
// core stays unaware of all this: it only sees an observer that says stop.

#include <odeval/core/integrate.hpp>
#include <odeval/reference/interrupted.hpp>

#include <stop_token>

namespace odeval::execution {

inline void throw_if_interrupted(const std::stop_token& stop) {
  if (stop.stop_requested()) throw Interrupted();
}

// integrate(), but a triggered `stop` ends it with Interrupted. The token is
// read at every step: one atomic load, against at least one force
// evaluation, and the longest steps (an implicit method's Newton iteration
// on a large cloth) last milliseconds, so the run stops within one.
template <class S, class Observer>
IntegrationOutcome integrate_interruptibly(const std::stop_token& stop, const BasicParticleSystem<S>& system,
                                           BasicIntegrator<S>& integrator, BasicState<S>& state, Real t0, Real h,
                                           std::int64_t steps, Observer&& observer) {
  bool interrupted = false;
  const IntegrationOutcome out =
      integrate(system, integrator, state, t0, h, steps, [&](std::int64_t k, Real t, const BasicState<S>& s) {
        if (stop.stop_requested()) {
          interrupted = true;
          return false;
        }
        return observer(k, t, s);
      });
  if (interrupted) throw Interrupted();
  return out;
}

}  // namespace odeval::execution

#pragma once
// The kick-drift-kick step shared by velocity Verlet and the compositions
// built from it:
//   v_half = v + (h/2) a(t, x, v)
//   x'     = x + h v_half
//   v'     = v_half + (h/2) a(t + h, x', v_half)
// With position-only forces the end-of-step acceleration is the next step's
// start-of-step one ("first same as last"), so a step costs one evaluation.
// With velocity-dependent forces both kicks are explicit in the velocity in
// hand and every step re-evaluates: the scheme is then first order.

#include <odeval/core/integrator.hpp>

namespace odeval {

template <class S>
class BasicVerletKernel {
 public:
  template <class Evaluate>
  void step(const BasicParticleSystem<S>& system, BasicState<S>& s, S t, S h, Evaluate&& evaluate) {
    if (a_.cols() != s.size()) {
      a_.resize(3, s.size());
      valid_ = false;
    }
    if (!valid_) evaluate(t, s.x(), s.v(), a_);
    s.v() += (h / 2) * a_;
    s.x() += h * s.v();
    evaluate(t + h, s.x(), s.v(), a_);
    s.v() += (h / 2) * a_;
    valid_ = !system.velocity_dependent();
  }

  void reset() { valid_ = false; }

 private:
  typename Shapes<S>::Matrix3X a_;
  bool valid_ = false;
};

}  // namespace odeval

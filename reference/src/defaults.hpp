#pragma once
// The default settings of every numerical reference, in one place (docs/references.md
// lists them). Chosen and tested against the closed forms by
// tests/reference (the accuracy bars); CVODE's global error is not monotone
// in its tolerance, so a change here must be re-checked by those tests, not
// assumed to help.
//
//   cvode-adams, cvode-bdf : rtol = 1e-14, atol = 1e-14 x (L, V)
//   gsl-rk8pd              : rtol = 1e-13, atol = 1e-13 x (L, V)
//   gsl-rkf45, gsl-msbdf   : rtol = 1e-12, atol = 1e-12 x (L, V)
//   rkf78-long-double      : rtol = 1e-16, atol = 1e-16 x (L, V)
//   max steps              : 1e6 per output interval (CVODE's own default, 500, is far too
//                            few at these tolerances)
//   CVODE BDF linear solver: dense up to 100 particles, sparse KLU above
//   gsl-msbdf              : dense Jacobian, at most 500 particles

#include <odeval/core/real.hpp>

namespace odeval::defaults {

inline constexpr Real kCvodeRelativeTolerance = 1e-14;
inline constexpr Real kCvodeAbsoluteTolerance = 1e-14;
inline constexpr Real kGslRk8pdTolerance = 1e-13;
// rkf45 (order 5) and msbdf (order <= 5) need ~10x more steps per digit than
// rk8pd; one decade looser keeps them usable as secondary references.
inline constexpr Real kGslLowOrderTolerance = 1e-12;
// The extended-precision reference: 1000 times long double's epsilon
// (1.1e-19), so that its own error can be measured by self-convergence at
// 1e-19 (tau / 1000). Tighter than 1e-19 its error stops falling: the
// rounding of its thousands of steps takes over (the Kepler orbit e = 0.6
// over 10 periods, against the closed form in long double: 4.5e-14 at
// 1e-16, 3.1e-15 at 1e-17, 3.0e-16 at 1e-18, 5.0e-16 at 1e-19, 1.2e-15 at
// 1e-20; the orbit turns each rounding of its energy into a phase error
// growing with t), and the steps multiply (docs/references.md).
inline constexpr Real kExtendedTolerance = 1e-16;
inline constexpr long kMaxStepsPerOutput = 1'000'000;
inline constexpr Index kDenseMaxParticles = 100;
// gsl-msbdf forms a dense (6N)^2 Jacobian: refused above this size (9e6 reals).
inline constexpr Index kGslDenseMaxParticles = 500;

}  // namespace odeval::defaults

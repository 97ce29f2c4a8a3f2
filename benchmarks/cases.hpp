#pragma once
// The systems the benchmarks step, by name:
//   cloth16, cloth64, cloth256, rope   built-in problems (damped springs + gravity)
//   cloth16-undamped, ...              the same cloth with every spring's damping 0
//   cloth16-grid, cloth64-grid-undamped, ...
//                                      the same, with the cloth's own GridSprings
//                                      (the stencil kernel); without "-grid" a
//                                      cloth's springs are the generic edge list,
//                                      SpringNetwork(GridSprings::edges())
//   nbody3, nbody100, nbody1000        Newtonian gravitation, seeded initial state
//   <case>-float                       a spring case in single precision
//                                      (FloatBenchCase, CaseLibrary::get_float)
// Spring cases carry their plain-array copy for the baselines. Cases are built
// on first use (a 256 x 256 cloth takes a moment) and kept by the library
// object, which main owns.

#include "plain_springs.hpp"

#include <odeval/core/particle_system.hpp>
#include <odeval/core/state.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace odeval::bench {

struct BenchCase {
  std::string name;
  ParticleSystem system;
  State initial;
  Real dt;                                 // the step every method takes on this case
  std::optional<PlainSpringSystem> plain;  // spring cases only
};

// A spring case in float, "<case>-float": the double case's system and
// initial state by scalar_cast<float> (every parameter and coordinate rounded
// to nearest; an edge list stays an edge list, a GridSprings the stencil
// kernel on the same instruction set), so that a float row and its double
// row differ in the scalar only.
struct FloatBenchCase {
  std::string name;
  BasicParticleSystem<float> system;
  BasicState<float> initial;
  float dt;
};

// Throws std::invalid_argument on an unknown name, or when a plain copy does
// not reproduce the core's accelerations to rounding.
[[nodiscard]] BenchCase make_case(std::string_view name);

// `name` without its "-float" suffix names the double case. Throws
// std::invalid_argument on a name without the suffix, on a case that is not
// a spring case, or when the float accelerations are not the double ones to
// float's rounding.
[[nodiscard]] FloatBenchCase make_float_case(std::string_view name, const BenchCase& double_case);

class CaseLibrary {
 public:
  [[nodiscard]] const BenchCase& get(std::string_view name);
  // "<case>-float", built from get("<case>").
  [[nodiscard]] const FloatBenchCase& get_float(std::string_view name);

 private:
  std::map<std::string, std::unique_ptr<BenchCase>, std::less<>> cases_;
  std::map<std::string, std::unique_ptr<FloatBenchCase>, std::less<>> float_cases_;
};

}  // namespace odeval::bench

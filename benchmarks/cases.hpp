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
// Spring cases carry their plain-array copy for the baselines. Cases are built
// on first use (a 256 x 256 cloth takes a moment) and kept by the library
// object, which main owns.

#include "plain_springs.hpp"

#include <odeval/core/particle_system.hpp>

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

// Throws std::invalid_argument on an unknown name, or when a plain copy does
// not reproduce the core's accelerations to rounding.
[[nodiscard]] BenchCase make_case(std::string_view name);

class CaseLibrary {
 public:
  [[nodiscard]] const BenchCase& get(std::string_view name);

 private:
  std::map<std::string, std::unique_ptr<BenchCase>, std::less<>> cases_;
};

}  // namespace odeval::bench

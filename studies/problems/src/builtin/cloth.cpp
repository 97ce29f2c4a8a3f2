#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>

#include "builtin.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval::builtin {

namespace {

constexpr Real kStiffness = 50;  // N/m, structural and shear
constexpr Real kBendStiffness = 10;
constexpr Real kDamping = 0.02;  // N s/m: damping ratio ~0.05 on the fastest modes

}  // namespace

// An n x n grid laid flat in the x-z plane, pinned at the two corners of its
// z = 0 edge and released at rest: it falls and swings under gravity like a
// flag on two hooks (the course's animation case).
Problem cloth_grid(const ClothSprings& springs_of, int n, bool bending) {
  if (n < 2 || n > 1000) {
    throw std::invalid_argument("cloth size: expected an integer in [2, 1000], got " + std::to_string(n));
  }
  const auto at = [n](int i, int j) { return static_cast<Index>(j) * n + i; };
  const Index count = static_cast<Index>(n) * n;
  const Real spacing = kClothSide / static_cast<Real>(n - 1);
  const Real m = kClothMass / static_cast<Real>(count);
  std::vector<bool> pinned(static_cast<std::size_t>(count), false);
  pinned[static_cast<std::size_t>(at(0, 0))] = true;
  pinned[static_cast<std::size_t>(at(n - 1, 0))] = true;

  Problem p;
  p.system = ParticleSystem(VectorX::Constant(count, m), pinned);
  p.initial = State(count);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) p.initial.x().col(at(i, j)) = Vec3(spacing * i, 0, spacing * j);
  }
  // A regular grid, so the springs are a GridSprings (the stencil kernel,
  // several times faster than an edge list; grid_springs.hpp). Rest lengths
  // from the initial positions, spring by spring, as an edge list would take
  // them: the grid's coordinates are rounded, so a family's lengths differ in
  // the last bits.
  const Real k = springs_of.stiffness;
  const Real nu = springs_of.damping;
  std::vector<GridSpringFamily> families = {
      {1, 0, k, nu, std::nullopt},   // structural
      {0, 1, k, nu, std::nullopt},   //
      {1, 1, k, nu, std::nullopt},   // shear
      {-1, 1, k, nu, std::nullopt},  //
  };
  // Offset 2 needs a grid of 3 or more: a 2 x 2 cloth has no bending springs.
  if (bending && n > 2) {
    families.push_back({2, 0, springs_of.bend_stiffness, nu, std::nullopt});
    families.push_back({0, 2, springs_of.bend_stiffness, nu, std::nullopt});
  }
  p.system.add(std::make_shared<GridSprings>(n, n, std::move(families), p.initial.x()));
  p.system.add(std::make_shared<UniformGravity>());
  return p;
}

Problem cloth(const ProblemOptions& options) {
  Problem p = cloth_grid({kStiffness, kBendStiffness, kDamping}, options.cloth_size, options.cloth_bending);
  // The first eighth of the fall, sampled 5 times, on a short ladder from
  // h w_max <= 0.25: the cloth is the costliest problem (hundreds of
  // particles, about a thousand springs).
  const Index count = p.system.size();
  set_swinging_network_scales(p, p.system.masses()[0] * static_cast<Real>(count - 2), kClothSide, 5, 0.25, 5);
  // No position error over the drift span (two swings, 4 s): the swinging
  // cloth amplifies a difference of 1e-13 to O(1) by then, so no reference
  // vouches for it (gsl-rk8pd at 1e-13 and rkf78-long-double at 1e-16 part
  // by 0.25 L at 4 s, and rk8pd's error measured against rkf78-long-double
  // is 0.13 L, which flags every position error of the drift study).
  // The drift run reports the energy budget; the convergence study, over
  // the first eighth of the fall, the position error.
  p.run.drift_position_error = false;
  return p;
}

}  // namespace odeval::builtin

#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>

#include "builtin.hpp"

namespace odeval::builtin {

// 20 masses of 0.01 kg, 5 cm apart, on damped springs (k = 400 N/m: the top
// spring stretches about 10 % when the rope hangs), pinned at the first
// particle and released at rest from a straight horizontal line.
Problem rope(const ProblemOptions& /*options*/) {
  constexpr Index n = 20;
  constexpr Real m = 0.01;
  constexpr Real spacing = 0.05;
  constexpr Real k = 400;
  constexpr Real nu = 0.1;
  std::vector<bool> pinned(n, false);
  pinned[0] = true;
  Problem p;
  p.system = ParticleSystem(VectorX::Constant(n, m), pinned);
  p.initial = State(n);
  for (Index i = 0; i < n; ++i) p.initial.x().col(i) = Vec3(spacing * static_cast<Real>(i), 0, 0);
  std::vector<Spring> springs;
  for (Index i = 0; i + 1 < n; ++i) {
    springs.push_back({i, i + 1, k, (p.initial.x().col(i + 1) - p.initial.x().col(i)).norm(), nu});
  }
  p.system.add(std::make_shared<SpringNetwork>(std::move(springs), n));
  p.system.add(std::make_shared<UniformGravity>());

  // A quarter swing, sampled 10 times; the ladder starts at h w_max <= 0.2,
  // where the springs' fastest mode is resolved.
  set_swinging_network_scales(p, m * static_cast<Real>(n - 1), spacing * static_cast<Real>(n - 1), 10, 0.2, 8);
  return p;
}

}  // namespace odeval::builtin

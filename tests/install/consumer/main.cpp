// Built against an installed odeval: a mass on a spring to a pinned anchor,
// integrated with symplectic Euler through the public API; its energy must stay
// within a few percent of the initial one (h w = 0.02). Also compiles the C
// plugin header.
#include <odeval/plugin.h>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrators/symplectic_euler.hpp>
#include <odeval/core/particle_system.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

static_assert(ODEVAL_PLUGIN_ABI_VERSION == 1u, "the installed plugin.h describes ABI version 1");

int main() {
  using namespace odeval;
  // Particle 0 pinned at the origin, particle 1 (mass 1) at rest length 1 + 0.1
  // on a spring of stiffness 4: w = 2.
  ParticleSystem system(VectorX::Ones(2), {true, false});
  system.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 4.0, 1.0, 0.0}}, 2));
  State state(2);
  state.x().col(1) = Vec3(1.1, 0, 0);

  const Real e0 = system.energy(state);
  Real worst = 0;
  SymplecticEuler integrator;
  const IntegrationOutcome out =
      integrate(system, integrator, state, 0.0, 0.01, 2000, [&](std::int64_t, Real, const State& s) {
        worst = std::max(worst, std::abs(system.energy(s) - e0) / e0);
        return true;
      });
  std::printf("plugin ABI %u, %lld steps, energy %.6g, max relative energy error %.3g\n",
              static_cast<unsigned>(ODEVAL_PLUGIN_ABI_VERSION), static_cast<long long>(out.steps), e0, worst);
  if (out.diverged || out.steps != 2000 || !(e0 > 0) || !(worst < 0.05) || !(worst > 0)) {
    std::printf("odeval consumer: FAILED\n");
    return 1;
  }
  std::printf("odeval consumer: ok\n");
  return 0;
}

// The step of a game loop as an odeval plugin, in C++: symplectic Euler as
// games write it, velocity first, then the position with the new velocity:
//   v' = v + h a(t, x, v)
//   x' = x + h v'
// Order 1; symplectic for position-only forces (a kick then a drift), so its
// energy error stays bounded where explicit Euler's grows. One force
// evaluation a step.
#include <odeval/plugin.h>

#include <cstddef>
#include <vector>

namespace {

// Per-run scratch: the accelerations of one step.
struct GameLoop {
  explicit GameLoop(std::size_t n_particles) : a(3 * n_particles) {}
  std::vector<double> a;
};

void* create(std::size_t n_particles) {
  // No exception may cross into odeval's C interface: out of memory is NULL.
  try {
    return new GameLoop(n_particles);
  } catch (...) {
    return nullptr;
  }
}

void destroy(void* state) { delete static_cast<GameLoop*>(state); }

int step(void* state, std::size_t n, double* x, double* v, double t, double h, const odeval_force_callbacks* f,
         char* /*message*/, std::size_t /*message_size*/) {
  auto& s = *static_cast<GameLoop*>(state);
  if (f->accelerations(f->ctx, t, x, v, s.a.data()) != 0) return 1;
  for (std::size_t i = 0; i < 3 * n; ++i) {
    v[i] += h * s.a[i];
    x[i] += h * v[i];
  }
  return 0;
}

}  // namespace

extern "C" ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "game-loop", 1, 1, 1, create, destroy, step};
  return &plugin;
}

/* A deliberately wrong plugin: explicit Euler under the name "leapfrog",
 * claiming symplectic order 1:
 *   x' = x + h v,  v' = v + h a(t, x, v)
 * Its energy grows without bound, so the leapfrog gates (order 2, bounded
 * drift, an O(h^2) energy error) must fail on it. */
#include <odeval/plugin.h>

#include <stdlib.h>

static void* create(size_t n_particles) { return malloc(3 * n_particles * sizeof(double) + 1); }

static void destroy(void* state) { free(state); }

static int step(void* state, size_t n, double* x, double* v, double t, double h, const odeval_force_callbacks* f,
                char* message, size_t message_size) {
  double* a = state;
  size_t i;
  (void)message;
  (void)message_size;
  if (f->accelerations(f->ctx, t, x, v, a) != 0) return 1;
  for (i = 0; i < 3 * n; ++i) {
    x[i] += h * v[i];
    v[i] += h * a[i];
  }
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "leapfrog", 1, 1, 1, create, destroy, step};
  return &plugin;
}

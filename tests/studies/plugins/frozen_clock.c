/* Leapfrog whose clock stops at the start of the step: both kicks evaluate
 * the force at t, the second one at x' and the velocity in hand but at t
 * instead of t + h. Nothing that depends on x and v alone can see it (it is
 * leapfrog there, digit for digit); a force of t makes it first order. A test
 * plugin: the claimed gates on spring-driven must catch it. */
#include <odeval/plugin.h>

#include <stdlib.h>

static void* frozen_create(size_t n_particles) {
  return malloc(3 * n_particles * sizeof(double) + 1); /* + 1: never malloc(0) */
}

static void frozen_destroy(void* state) { free(state); }

static int frozen_step(void* state, size_t n, double* x, double* v, double t, double h,
                       const odeval_force_callbacks* f, char* message, size_t message_size) {
  double* a = state;
  const size_t count = 3 * n;
  size_t i;
  (void)message;
  (void)message_size;
  if (f->accelerations(f->ctx, t, x, v, a) != 0) return 1;
  for (i = 0; i < count; ++i) v[i] += h / 2 * a[i];
  for (i = 0; i < count; ++i) x[i] += h * v[i];
  if (f->accelerations(f->ctx, t, x, v, a) != 0) return 1; /* the slip: t, not t + h */
  for (i = 0; i < count; ++i) v[i] += h / 2 * a[i];
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {ODEVAL_PLUGIN_ABI_VERSION,
                                          sizeof(odeval_plugin_v1),
                                          "frozen-clock", /* name */
                                          2,              /* order */
                                          1,              /* order with velocity-dependent forces */
                                          1,              /* symplectic */
                                          frozen_create,
                                          frozen_destroy,
                                          frozen_step};
  return &plugin;
}

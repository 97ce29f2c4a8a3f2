/* A test plugin that exercises both callbacks each step: one acceleration,
 * one Jacobian product, then
 *   x' = x + h v,  v' = v + h (a + K v)    (K = M^-1 df/dx, applied to v)
 * The test repeats the same step with odeval's own functions and expects the
 * same numbers, and counts one force and one Jacobian evaluation a step. */
#include <odeval/plugin.h>

#include <stdlib.h>

typedef struct probe {
  double* a;
  double* zero;
  double* kv;
} probe;

static void destroy(void* state) {
  probe* p = state;
  free(p->a);
  free(p->zero);
  free(p->kv);
  free(p);
}

static void* create(size_t n_particles) {
  const size_t bytes = 3 * n_particles * sizeof(double) + 1;
  probe* p = calloc(1, sizeof *p);
  if (!p) return NULL;
  p->a = malloc(bytes);
  p->zero = calloc(1, bytes);
  p->kv = malloc(bytes);
  if (!p->a || !p->zero || !p->kv) {
    destroy(p);
    return NULL;
  }
  return p;
}

static int step(void* state, size_t n, double* x, double* v, double t, double h, const odeval_force_callbacks* f,
                char* message, size_t message_size) {
  probe* p = state;
  size_t i;
  (void)message;
  (void)message_size;
  if (f->accelerations(f->ctx, t, x, v, p->a) != 0) return 1;
  if (f->jacobian_apply(f->ctx, t, x, v, v, p->zero, p->kv) != 0) return 1;
  for (i = 0; i < 3 * n; ++i) {
    x[i] += h * v[i];
    v[i] += h * (p->a[i] + p->kv[i]);
  }
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "jacobian-probe", 1, 0, 0, create, destroy, step};
  return &plugin;
}

/* Leapfrog (kick-drift-kick) as an odeval plugin, in C99:
 *   v_half = v + (h/2) a(t, x, v)
 *   x'     = x + h v_half
 *   v'     = v_half + (h/2) a(t + h, x', v_half)
 * Order 2, symplectic and time-symmetric for position-only forces; with
 * velocity-dependent forces the kicks see the velocity in hand: order 1.
 *
 * Build: gcc -std=c99 -O2 -shared -fPIC -fvisibility=hidden -I core/include examples/plugins/leapfrog.c -o
 * libleapfrog.so Gate:  odeval gate --plugin ./libleapfrog.so --gates examples/plugins/leapfrog.gates.json */
#include <odeval/plugin.h>

#include <stdlib.h>

/* Per-run state: the acceleration buffer, and whether it holds a(t, x) of the
 * state about to be stepped (first same as last: with position-only forces the
 * end-of-step acceleration is the next step's start-of-step one). */
typedef struct leapfrog_state {
  double* a;
  int a_is_current;
} leapfrog_state;

static void* leapfrog_create(size_t n_particles) {
  leapfrog_state* s = malloc(sizeof *s);
  if (!s) return NULL;
  s->a = malloc(3 * n_particles * sizeof *s->a + 1); /* + 1: never malloc(0) */
  s->a_is_current = 0;
  if (!s->a) {
    free(s);
    return NULL;
  }
  return s;
}

static void leapfrog_destroy(void* state) {
  leapfrog_state* s = state;
  free(s->a);
  free(s);
}

static void kick(size_t count, double* v, const double* a, double dt) {
  size_t i;
  for (i = 0; i < count; ++i) v[i] += dt * a[i];
}

static int leapfrog_step(void* state, size_t n, double* x, double* v, double t, double h,
                         const odeval_force_callbacks* f, char* message, size_t message_size) {
  leapfrog_state* s = state;
  const size_t count = 3 * n;
  size_t i;
  (void)message;
  (void)message_size;
  if (!s->a_is_current && f->accelerations(f->ctx, t, x, v, s->a) != 0) return 1;
  kick(count, v, s->a, h / 2);
  for (i = 0; i < count; ++i) x[i] += h * v[i];
  if (f->accelerations(f->ctx, t + h, x, v, s->a) != 0) return 1;
  kick(count, v, s->a, h / 2);
  s->a_is_current = !f->velocity_dependent;
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {ODEVAL_PLUGIN_ABI_VERSION,
                                          sizeof(odeval_plugin_v1),
                                          "leapfrog", /* name */
                                          2,          /* order */
                                          1,          /* order with velocity-dependent forces */
                                          1,          /* symplectic */
                                          leapfrog_create,
                                          leapfrog_destroy,
                                          leapfrog_step};
  return &plugin;
}

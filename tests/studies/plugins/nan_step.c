/* A plugin whose step leaves NaN in the state from t = 1 on, without saying
 * so: odeval must report a divergence at that time, never crash. */
#include <odeval/plugin.h>

#include <math.h>

static int step(void* state, size_t n, double* x, double* v, double t, double h, const odeval_force_callbacks* f,
                char* message, size_t message_size) {
  size_t i;
  (void)state;
  (void)f;
  (void)message;
  (void)message_size;
  for (i = 0; i < 3 * n; ++i) x[i] += h * v[i];
  if (t >= 1) x[0] = NAN;
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "nan-step", 1, 0, 0, 0, 0, step};
  return &plugin;
}

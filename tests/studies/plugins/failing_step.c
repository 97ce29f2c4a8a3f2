/* A plugin whose step fails after t = 1 with a message, as an implicit
 * method's solver may: the run must end in a failure row naming the time
 * and the message, never a crash. */
#include <odeval/plugin.h>

#include <stdio.h>

static int step(void* state, size_t n, double* x, double* v, double t, double h, const odeval_force_callbacks* f,
                char* message, size_t message_size) {
  size_t i;
  (void)state;
  (void)f;
  if (t >= 1) {
    snprintf(message, message_size, "the solver gave up");
    return 7;
  }
  for (i = 0; i < 3 * n; ++i) x[i] += h * v[i];
  return 0;
}

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "failing-step", 1, 0, 0, 0, 0, step};
  return &plugin;
}

/* A plugin description without its required step function. */
#include <odeval/plugin.h>

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {
      ODEVAL_PLUGIN_ABI_VERSION, sizeof(odeval_plugin_v1), "stepless", 1, 0, 0, 0, 0, 0};
  return &plugin;
}

/* A plugin built for an ABI version this odeval does not know (99): odeval
 * must refuse it by its version, before reading any other field. */
#include <odeval/plugin.h>

ODEVAL_PLUGIN_EXPORT const odeval_plugin_v1* odeval_plugin(void) {
  static const odeval_plugin_v1 plugin = {99u, sizeof(odeval_plugin_v1), "from-the-future", 2, 1, 1, 0, 0, 0};
  return &plugin;
}

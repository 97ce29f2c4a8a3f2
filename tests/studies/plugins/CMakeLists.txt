# Plugins for the tests: deliberately wrong schemes under the example
# plugins' names, and libraries that odeval must refuse with a message.
foreach(plugin euler_as_leapfrog game_loop_old_velocity no_symbol abi_version_99 no_step failing_step nan_step
               jacobian_probe frozen_clock)
  odeval_plugin_module(test_plugin_${plugin} ${plugin}.c)
endforeach()
# The example leapfrog again, for the unit tests (the examples may be off).
odeval_plugin_module(test_plugin_leapfrog ${PROJECT_SOURCE_DIR}/examples/plugins/leapfrog.c)

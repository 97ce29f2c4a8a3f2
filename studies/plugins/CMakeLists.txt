# odeval::plugins: integrators from shared libraries that export
# odeval_plugin (include/odeval/plugin.h, the C ABI, installed for plugin
# authors), adapted to the studies' integrators.
add_library(odeval_plugins
  src/plugin_library.cpp
  src/plugin_integrator.cpp)
add_library(odeval::plugins ALIAS odeval_plugins)
target_include_directories(odeval_plugins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_plugins PUBLIC odeval::execution odeval_plugin_abi
                                   PRIVATE ${CMAKE_DL_LIBS})
odeval_target_options(odeval_plugins)

# The plugin ABI alone, header-only: what a plugin compiles against.
add_library(odeval_plugin_abi INTERFACE)
add_library(odeval::plugin_abi ALIAS odeval_plugin_abi)
target_include_directories(odeval_plugin_abi INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

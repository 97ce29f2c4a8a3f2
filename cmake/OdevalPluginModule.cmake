# odeval_plugin_module(<target> <source>...): an integrator plugin
# (studies/plugins/include/odeval/plugin.h) as a MODULE library, loaded with dlopen and
# never linked, exporting only odeval_plugin (hidden visibility, C99 for C
# sources). Used by the example plugins and the test plugins.
function(odeval_plugin_module target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE odeval::plugin_abi)
  set_target_properties(${target} PROPERTIES
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  odeval_target_options(${target})
endfunction()

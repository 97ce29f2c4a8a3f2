# Integrators as plugins (docs/plugins.md, "Plugins"): shared
# libraries that an unmodified odeval binary loads with --plugin. They need
# nothing of odeval but its C header, studies/plugins/include/odeval/plugin.h.
odeval_plugin_module(leapfrog leapfrog.c)
odeval_plugin_module(game_loop game_loop.cpp)

# Each passes the gates of its scheme's theory.
add_test(NAME example.plugin.leapfrog
         COMMAND odeval gate --no-cache --plugin $<TARGET_FILE:leapfrog>
                 --gates ${CMAKE_CURRENT_SOURCE_DIR}/leapfrog.gates.json)
add_test(NAME example.plugin.game_loop
         COMMAND odeval gate --no-cache --plugin $<TARGET_FILE:game_loop>
                 --gates ${CMAKE_CURRENT_SOURCE_DIR}/game_loop.gates.json)
# ... and, without a gates file, the gates of what it claims (order,
# symplectic flag: `odeval gate --plugin LIB`).
add_test(NAME example.plugin.leapfrog_claims COMMAND odeval gate --no-cache --plugin $<TARGET_FILE:leapfrog>)
add_test(NAME example.plugin.game_loop_claims COMMAND odeval gate --no-cache --plugin $<TARGET_FILE:game_loop>)
set_tests_properties(example.plugin.leapfrog example.plugin.game_loop example.plugin.leapfrog_claims
                     example.plugin.game_loop_claims PROPERTIES LABELS gates TIMEOUT 300)

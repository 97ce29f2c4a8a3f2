# studies/: the problems and everything that runs them, one room per job,
# each a library with its own headers (include/odeval/<room>/) and namespace.
# Rooms depend only on the rooms above them in this list:
#   json_input  the JSON readers' checked values (scene files, gates files)
#   problems    the problem catalog and scene files
#   execution   what a study takes: integrators, run control, parallel cases
#   output      tables, their files and publication, run records, merge
#   references  a problem's reference at its output times: solved, cached,
#               its own error measured; the error metrics
#   plugins     integrators from shared libraries (the C ABI, odeval/plugin.h)
#   runs        the studies: convergence, drift, stability, work-precision,
#               advice, cross-checks, trajectories, the manifest
#   gates       accuracy gates read from JSON and run on the studies
#   cli         the odeval command
find_package(Threads REQUIRED)

add_subdirectory(json_input)
add_subdirectory(problems)
add_subdirectory(execution)
add_subdirectory(output)
add_subdirectory(references)
add_subdirectory(plugins)
add_subdirectory(runs)
add_subdirectory(gates)

# Every room, for the odeval command, the tests and the examples.
add_library(odeval_studies INTERFACE)
add_library(odeval::studies ALIAS odeval_studies)
target_link_libraries(odeval_studies INTERFACE odeval::execution odeval::output odeval::references
                                               odeval::plugins odeval::runs odeval::gates)

add_subdirectory(cli)

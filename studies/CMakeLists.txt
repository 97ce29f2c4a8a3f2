# studies/: the problem catalog and scene files (problems/), the study runners
# and the odeval command line.
add_subdirectory(problems)

set(ODEVAL_GENERATED_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_custom_target(odeval_git_revision
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${ODEVAL_GENERATED_DIR}/odeval_git_revision.hpp
          -P "${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake"
  BYPRODUCTS "${ODEVAL_GENERATED_DIR}/odeval_git_revision.hpp"
  COMMENT "Recording the git revision")

# The default gates, compiled in so that `odeval gate` needs no file at run
# time; editing gates.json re-runs the configure step.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/gates.json" _gates_json)
# In pieces of at most 16 000 characters, one raw string literal each: C++
# compilers need only support literals of 65 536 (clang's -Woverlength-strings).
set(ODEVAL_DEFAULT_GATES_JSON "")
string(LENGTH "${_gates_json}" _gates_length)
set(_gates_at 0)
while(_gates_at LESS _gates_length)
  string(SUBSTRING "${_gates_json}" ${_gates_at} 16000 _gates_piece)
  string(APPEND ODEVAL_DEFAULT_GATES_JSON "    R\"odeval_gates(${_gates_piece})odeval_gates\",\n")
  math(EXPR _gates_at "${_gates_at} + 16000")
endwhile()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gates.json")
configure_file(src/default_gates.hpp.in "${ODEVAL_GENERATED_DIR}/odeval_default_gates.hpp" @ONLY)

add_library(odeval_studies
  src/metrics.cpp
  src/fit.cpp
  src/table.cpp
  src/output.cpp
  src/progress.cpp
  src/study_inputs.cpp
  src/problem_reference.cpp
  src/reference_error.cpp
  src/crosscheck.cpp
  src/sha256.cpp
  src/reference_key.cpp
  src/reference_cache.cpp
  src/reference_source.cpp
  src/convergence.cpp
  src/drift.cpp
  src/stability.cpp
  src/linear_step_map.cpp
  src/workprecision.cpp
  src/cost.cpp
  src/advice.cpp
  src/trajectories.cpp
  src/merge.cpp
  src/publication.cpp
  src/run_record.cpp
  src/manifest.cpp
  src/gate_file.cpp
  src/claimed_gates.cpp
  src/gate_run.cpp
  src/memory_estimate.cpp
  src/plugin_library.cpp
  src/plugin_integrator.cpp)
add_library(odeval::studies ALIAS odeval_studies)
add_dependencies(odeval_studies odeval_git_revision)
target_include_directories(odeval_studies
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${ODEVAL_GENERATED_DIR}
          # The scene reader's JSON helpers (json_node.hpp, did_you_mean.hpp),
          # reused by the gates-file reader.
          ${CMAKE_CURRENT_SOURCE_DIR}/problems/src)
find_package(Threads REQUIRED)
target_link_libraries(odeval_studies PUBLIC odeval::problems odeval::reference nlohmann_json::nlohmann_json
                                            Threads::Threads)
# dlopen, for plugin integrators; libcrypto, for SHA-256.
target_link_libraries(odeval_studies PRIVATE ${CMAKE_DL_LIBS} OpenSSL::Crypto)
odeval_target_options(odeval_studies)
# Part of the reference cache's key: a Debug and a Release build may round
# differently, so they never share an entry.
set_source_files_properties(src/reference_key.cpp PROPERTIES
  COMPILE_DEFINITIONS "ODEVAL_BUILD_TYPE=\"$<CONFIG>\"")

add_subdirectory(cli)

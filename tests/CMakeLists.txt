find_package(GTest REQUIRED)
include(GoogleTest)

# odeval_test(<name> SOURCES ... LIBS ...): one GoogleTest executable whose
# cases ctest discovers one by one.
function(odeval_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  odeval_target_options(${name})
  odeval_precompile_headers(${name} <gtest/gtest.h> <Eigen/Core>)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

odeval_test(core_tests
  SOURCES
    core/springs_test.cpp
    core/grid_springs_test.cpp
    core/gravitation_test.cpp
    core/newton_third_law_test.cpp
    core/jacobian_test.cpp
    core/energy_test.cpp
    core/integrator_step_test.cpp
    core/oscillator_invariants_test.cpp
    core/integrator_properties_test.cpp
    core/integrate_test.cpp
    core/implicit_test.cpp
    core/baraff_witkin_test.cpp
    core/newton_matrix_reuse_test.cpp
    core/step_matrix_test.cpp
    core/pairwise_test.cpp
    core/block_sparse_matrix_test.cpp
    core/jacobian_product_test.cpp
    core/xpbd_test.cpp
  LIBS odeval::core
  LABELS unit)

# Its own executable: it replaces the global operator new to count allocations.
odeval_test(core_allocation_tests
  SOURCES core/allocation_test.cpp
  LIBS odeval::core
  LABELS unit)

add_subdirectory(reference)
add_subdirectory(problems)
add_subdirectory(studies)
add_subdirectory(report)
add_subdirectory(gates)
add_subdirectory(install)

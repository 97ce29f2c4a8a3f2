# Gating your own integrator through the C++ API (docs/plugins.md, "The C++
# route"). Builds inside odeval's tree (-DODEVAL_BUILD_EXAMPLES=ON, the
# default) and, once odeval installs a package config, on its own as a
# user's project would.
cmake_minimum_required(VERSION 3.25)
project(odeval_own_integrator LANGUAGES CXX)

if(NOT TARGET odeval::studies)
  find_package(odeval REQUIRED)
endif()

add_executable(own_integrator main.cpp)
target_link_libraries(own_integrator PRIVATE odeval::studies)
target_compile_features(own_integrator PRIVATE cxx_std_20)
# The gates file run when no path is given: the one beside this source.
target_compile_definitions(own_integrator PRIVATE
  OWN_INTEGRATOR_GATES="${CMAKE_CURRENT_SOURCE_DIR}/gates.json")
# odeval's warning flags, when built inside its tree; a standalone user
# project brings its own.
if(COMMAND odeval_target_options)
  odeval_target_options(own_integrator)
endif()

# Standalone, this is the top-level project and must enable testing itself;
# inside odeval's tree the top level has done so.
if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
endif()
add_test(NAME example.own_integrator
         COMMAND own_integrator "${CMAKE_CURRENT_SOURCE_DIR}/gates.json")
set_tests_properties(example.own_integrator PROPERTIES LABELS gates)

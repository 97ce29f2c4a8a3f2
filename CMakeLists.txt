cmake_minimum_required(VERSION 3.25)
project(odeval
  VERSION 0.1.0
  DESCRIPTION "Validation suite for particle-dynamics integrators"
  LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ODEVAL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ODEVAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ODEVAL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ODEVAL_BUILD_EXAMPLES "Build the examples (examples/)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OdevalTargetOptions)
include(OdevalReportPython)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2 REQUIRED)

add_subdirectory(core)       # physics and fixed-step integrators: Eigen only
add_subdirectory(reference)  # CVODE, GSL and closed forms: depends on core
add_subdirectory(studies)    # problems, studies and the odeval command

if(ODEVAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(), so that the examples' ctest tests are registered.
if(ODEVAL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

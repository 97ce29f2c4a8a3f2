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
option(ODEVAL_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/, clang only), every library with ASan and UBSan" OFF)
option(ODEVAL_PRECOMPILED_HEADERS "Precompile the heavy third-party headers (GoogleTest, Eigen, CLI11, nlohmann/json) of the test and command-line targets" ON)
option(ODEVAL_NATIVE "Compile every odeval target with -march=native, for benchmarking (Eigen's alignment must agree across them)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(OdevalTargetOptions)
include(OdevalPluginModule)
include(OdevalReportPython)
include(OdevalFuzzing)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2 REQUIRED)
# Boost.Odeint (headers only): the extended-precision reference.
find_package(Boost 1.74 REQUIRED)
# OpenSSL's libcrypto: SHA-256 (the reference cache's keys, run ids).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

# Benchmarks: on by default when their dependencies are found.
include(OdevalBenchmarkDependencies)
option(ODEVAL_BUILD_BENCHMARKS "Build the benchmarks (benchmarks/)" ${ODEVAL_BENCHMARKS_AVAILABLE})
string(REPLACE ";" " and " _benchmarks_missing_text "${ODEVAL_BENCHMARKS_MISSING}")
if(ODEVAL_BUILD_BENCHMARKS AND NOT ODEVAL_BENCHMARKS_AVAILABLE)
  message(FATAL_ERROR "odeval benchmarks: ODEVAL_BUILD_BENCHMARKS is ON but ${_benchmarks_missing_text} not found; "
                      "install it (scripts/install-deps) or configure with -DODEVAL_BUILD_BENCHMARKS=OFF")
elseif(ODEVAL_BUILD_BENCHMARKS)
  message(STATUS "odeval benchmarks: building benchmarks/ (Google Benchmark ${benchmark_VERSION}, "
                 "Boost ${Boost_VERSION}; -march=native: ${ODEVAL_NATIVE})")
elseif(ODEVAL_BENCHMARKS_AVAILABLE)
  message(STATUS "odeval benchmarks: off (ODEVAL_BUILD_BENCHMARKS=OFF)")
else()
  message(STATUS "odeval benchmarks: off, ${_benchmarks_missing_text} not found")
endif()

add_subdirectory(core)       # physics and fixed-step integrators: Eigen only
add_subdirectory(reference)  # CVODE, GSL and closed forms: depends on core
add_subdirectory(studies)    # problems, studies and the odeval command

# `cmake --install`: the odeval command, odeval::core and its headers, the
# plugin header and a find_package(odeval) config.
include(OdevalInstall)

if(ODEVAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(), so that the examples' ctest tests are registered.
if(ODEVAL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# After enable_testing(), for the benchmarks' smoke test.
if(ODEVAL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(ODEVAL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Finds what benchmarks/ needs: Google Benchmark (libbenchmark-dev) and the
# Boost headers for Odeint (libboost-dev; headers only, which the reference
# library requires too).
# Sets ODEVAL_BENCHMARKS_AVAILABLE and ODEVAL_BENCHMARKS_MISSING (what is not
# found, as Debian package names).
find_package(benchmark QUIET)
find_package(Boost 1.74 QUIET)
set(ODEVAL_BENCHMARKS_MISSING "")
if(NOT benchmark_FOUND)
  list(APPEND ODEVAL_BENCHMARKS_MISSING "Google Benchmark (libbenchmark-dev)")
endif()
if(NOT Boost_FOUND)
  list(APPEND ODEVAL_BENCHMARKS_MISSING "Boost headers (libboost-dev)")
endif()
if(ODEVAL_BENCHMARKS_MISSING)
  set(ODEVAL_BENCHMARKS_AVAILABLE OFF)
else()
  set(ODEVAL_BENCHMARKS_AVAILABLE ON)
endif()

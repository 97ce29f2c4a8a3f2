# odeval_benchmarks: cost per particle-step of the core integrators and of
# the baselines a user would compare them with (a hand-written loop,
# Boost.Odeint, GSL, CVODE), on the same force. Boost is used here only.
add_executable(odeval_benchmarks
  main.cpp
  cases.cpp
  plain_springs.cpp
  core_integrator_benchmarks.cpp
  xpbd_benchmarks.cpp
  force_benchmarks.cpp
  raw_loop_benchmarks.cpp
  odeint_benchmarks.cpp
  gsl_benchmarks.cpp
  cvode_benchmarks.cpp)
# Boost::headers is an imported target: its headers are included as SYSTEM,
# so their warnings do not fail a -Werror build.
target_link_libraries(odeval_benchmarks PRIVATE
  odeval::problems
  odeval::core
  benchmark::benchmark
  Boost::headers
  GSL::gsl
  odeval::sundials
  SUNDIALS::cvode_shared
  SUNDIALS::sunnonlinsolfixedpoint_shared)
odeval_target_options(odeval_benchmarks)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
set(_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}}")
if(ODEVAL_NATIVE)
  string(APPEND _bench_flags " -march=native")  # added by odeval_target_options
endif()
string(STRIP "${_bench_flags}" _bench_flags)
target_compile_definitions(odeval_benchmarks PRIVATE
  ODEVAL_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  ODEVAL_BENCH_FLAGS="${CMAKE_BUILD_TYPE}: ${_bench_flags}")

# The Markdown table (table.py): repetitions, medians, ratios to the raw loop.
find_program(ODEVAL_BENCH_PYTHON NAMES python3 REQUIRED)
add_custom_target(benchmark-table
  COMMAND "${ODEVAL_BENCH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/table.py" "$<TARGET_FILE:odeval_benchmarks>"
  DEPENDS odeval_benchmarks
  USES_TERMINAL
  COMMENT "Running the benchmarks (a few minutes) and printing the table")

# Smoke test: every family once on its smallest case (in double and, where
# it has float rows, in float), to keep the code from rotting. It asserts
# nothing about timing.
if(ODEVAL_BUILD_TESTS)
  add_test(NAME bench.smoke
           COMMAND odeval_benchmarks "--benchmark_filter=/(cloth16|cloth16-undamped|cloth16-grid|cloth16-float|cloth16-grid-float|rope|nbody3)$|^cvode/"
                   --benchmark_min_time=0.001)
  set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 10)
endif()

// odeval_benchmarks: every benchmark family in one binary, so that the
// table's ratios compare figures measured in the same run on the same cases.
// Google Benchmark's usual flags apply (--benchmark_filter,
// --benchmark_repetitions, --benchmark_format=json, ...).

#include "registration.hpp"

#include <benchmark/benchmark.h>
#include <gsl/gsl_errno.h>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  // GSL's handler aborts by default; the GSL benchmark checks every status.
  gsl_set_error_handler_off();

  odeval::bench::CaseLibrary cases;  // outlives every benchmark that reads it
  odeval::bench::register_core_integrator_benchmarks(cases);
  odeval::bench::register_xpbd_benchmarks(cases);
  odeval::bench::register_force_benchmarks(cases);
  odeval::bench::register_raw_loop_benchmarks(cases);
  odeval::bench::register_odeint_benchmarks(cases);
  odeval::bench::register_gsl_benchmarks(cases);
  odeval::bench::register_cvode_benchmarks(cases);

  // Recorded in the JSON context, for the table's header.
  benchmark::AddCustomContext("compiler", ODEVAL_BENCH_COMPILER);
  benchmark::AddCustomContext("compile_flags", ODEVAL_BENCH_FLAGS);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::cerr << "odeval_benchmarks: " << e.what() << '\n';
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}

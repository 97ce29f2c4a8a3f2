#pragma once
// Each benchmark family registers its cases under names
// "<family>/<method>/<case>" (table.py reads them back in that form).

#include "cases.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <string_view>

namespace odeval::bench {

// Registers run(state, case) as "<prefix>/<case>", timed in microseconds,
// and returns it (for settings such as a fixed number of iterations).
// The case is looked up when the benchmark runs, so only the selected
// benchmarks build their (possibly large) cases.
template <class Run>
benchmark::internal::Benchmark* register_case(CaseLibrary& cases, std::string_view prefix, std::string_view case_name,
                                              Run run) {
  const std::string name = std::string(prefix) + "/" + std::string(case_name);
  return benchmark::RegisterBenchmark(
             name.c_str(), [&cases, case_name, run](benchmark::State& state) { run(state, cases.get(case_name)); })
      ->Unit(benchmark::kMicrosecond);
}

// The same for a float case, "<case>-float" (CaseLibrary::get_float): run
// takes the FloatBenchCase.
template <class Run>
benchmark::internal::Benchmark* register_float_case(CaseLibrary& cases, std::string_view prefix,
                                                    std::string_view case_name, Run run) {
  const std::string name = std::string(prefix) + "/" + std::string(case_name);
  return benchmark::RegisterBenchmark(
             name.c_str(),
             [&cases, case_name, run](benchmark::State& state) { run(state, cases.get_float(case_name)); })
      ->Unit(benchmark::kMicrosecond);
}

void register_core_integrator_benchmarks(CaseLibrary& cases);  // core/<integrator>/<case>[-float]
void register_force_benchmarks(CaseLibrary& cases);            // force/core|raw|springs/<case>[-float]
void register_raw_loop_benchmarks(CaseLibrary& cases);         // raw/symplectic-euler.../<case>
void register_xpbd_benchmarks(CaseLibrary& cases);             // core/xpbd:substeps=S,iterations=N.../<case>
void register_odeint_benchmarks(CaseLibrary& cases);           // odeint/<stepper>/<case>
void register_gsl_benchmarks(CaseLibrary& cases);              // gsl/rk4/<case>
void register_cvode_benchmarks(CaseLibrary& cases);            // cvode/adams-serial|adams-odeval/<case>

}  // namespace odeval::bench

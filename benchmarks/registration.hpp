#pragma once
// Each benchmark family registers its cases under names
// "<family>/<method>/<case>" (table.py reads them back in that form).

#include "cases.hpp"

namespace odeval::bench {

void register_core_integrator_benchmarks(CaseLibrary& cases);  // core/<integrator>/<case>
void register_force_benchmarks(CaseLibrary& cases);            // force/core|raw/<case>
void register_raw_loop_benchmarks(CaseLibrary& cases);         // raw/symplectic-euler.../<case>
void register_odeint_benchmarks(CaseLibrary& cases);           // odeint/<stepper>/<case>
void register_gsl_benchmarks(CaseLibrary& cases);              // gsl/rk4/<case>
void register_cvode_benchmarks(CaseLibrary& cases);            // cvode/adams/<case>

}  // namespace odeval::bench

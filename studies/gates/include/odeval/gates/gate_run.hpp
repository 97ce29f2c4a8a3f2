#pragma once
// Running gates: the studies they need, each run once however many gates
// read it (an order gate needs a convergence ladder; the energy, drift-class,
// position-error and momentum gates at one dt and span share one long run;
// a stable_dt gate needs a bisection; a reference gate one reference solve),
// then one verdict per gate.

#include <odeval/gates/gates.hpp>
#include <odeval/output/table.hpp>
#include <odeval/runs/convergence.hpp>

#include <string>
#include <vector>

namespace odeval::gates {

struct GateResult {
  Gate gate;
  bool pass = false;
  std::optional<Real> measured;  // empty when nothing could be measured
  std::string measured_text;     // "1.002", "bounded", "diverged at t = 3.2", "no fit: ..."
  std::string bound_text;        // "[0.8, 1.2]", "<= 1e-09", "== bounded", ">= 1.9"
  std::string detail;            // why it failed, or what was measured against
  Real seconds = 0;              // wall time of the runs it read (shared runs are counted for each)
};

struct GateReport {
  std::vector<GateResult> results;  // in the order of the file
  Real seconds = 0;                 // wall time of the whole run
  [[nodiscard]] bool all_pass() const;
  [[nodiscard]] std::size_t failures() const;
  [[nodiscard]] output::Table table() const;    // gate, problem, subject, metric, measured, bound, verdict, detail
  [[nodiscard]] std::string junit_xml() const;  // one testsuite, one testcase per gate
};

// The convergence run an order gate reads on `p`.
[[nodiscard]] runs::ConvergenceSettings convergence_settings(const Gate& g, const Problem& p);

// Checks the names (check_gates), then runs what the gates need on
// `control.jobs` threads. A diverged run or a failed reference is a failing
// gate with the reason, never an exception.
[[nodiscard]] GateReport run_gates(const GateFile& file, const GateEnvironment& env,
                                   const execution::RunControl& control);

}  // namespace odeval::gates

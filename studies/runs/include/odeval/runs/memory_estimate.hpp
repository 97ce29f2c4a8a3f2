#pragma once
// How much memory a command will need, estimated before anything is
// allocated, so that a run too large for the machine is refused up front with
// the figure instead of being killed by the kernel's OOM killer halfway.
//
// An upper estimate of the dominant terms: the states a reference keeps at
// its output times, the solvers' work vectors and Jacobians, the implicit
// steps' Newton matrices, a trajectory's CSV text, the cells of the tables
// whose width grows with the particle count. Left out (each small beside
// those, or not predictable): the fill-in of sparse LU factorisations beyond
// the matrix itself (Eigen SparseLU in the implicit steps, KLU in CVODE; a
// nested ordering keeps it to a modest factor on the cloths' grids), the
// tables of per-dt or per-sample rows (bounded by the ladder and the sample
// count, not by the input), code, stacks and allocator slack.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/runs/convergence.hpp>
#include <odeval/runs/drift.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace odeval::runs {

struct MemoryTerm {
  std::string what;  // "cloth: gsl-rk8pd reference, 240 states of 1000000 particles"
  double bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  void add(std::string what, double bytes);
  void add(const MemoryEstimate& other);
  [[nodiscard]] double total() const;
  // The largest terms, biggest first: "A: 3.1 GB; B: 1.2 GB".
  [[nodiscard]] std::string largest(std::size_t count = 3) const;
};

// The bytes of one fixed-step run: the state and the integrator's buffers;
// for the implicit methods the Newton step matrix (dense up to 100 particles,
// else 3 x 3 blocks, one per particle and two per interacting pair).
[[nodiscard]] MemoryEstimate integration_memory(const Problem& p, const std::string& integrator);

// The bytes of a reference solution at `outputs` output times: the states
// kept (twice while it is cross-checked or cached), the solver's work vectors
// and Jacobian (CVODE BDF dense up to 100 particles, else sparse; GSL msbdf
// dense); with `measure_error`, the measuring solver's too.
[[nodiscard]] MemoryEstimate reference_memory(const Problem& p, const std::string& reference, std::size_t outputs,
                                              bool measure_error);

// The bytes of the studies' runs on `jobs` threads: every reference the
// study keeps, plus its `jobs` largest cases at once.
[[nodiscard]] MemoryEstimate convergence_memory(const std::vector<Problem>& problems,
                                                const std::vector<execution::IntegratorChoice>& integrators,
                                                const ConvergenceSettings& settings, unsigned jobs);
[[nodiscard]] MemoryEstimate drift_memory(const std::vector<Problem>& problems,
                                          const std::vector<execution::IntegratorChoice>& integrators,
                                          const DriftSettings& settings, unsigned jobs);
[[nodiscard]] MemoryEstimate stability_memory(const std::vector<Problem>& problems,
                                              const std::vector<execution::IntegratorChoice>& integrators,
                                              unsigned jobs);
// A trajectories table of `samples` rows per run (trajectories.hpp): a cell
// per coordinate of the widest problem, as table cells and as text.
[[nodiscard]] MemoryEstimate trajectories_memory(const std::vector<Problem>& problems,
                                                 const std::vector<execution::IntegratorChoice>& integrators,
                                                 int samples);

// The memory this process may use: the physical memory, or the cgroup's
// limit when one is set and smaller; ODEVAL_MEMORY_BYTES, when set, stands in
// for both (a shared machine's share; the tests' fixed machine). nullopt when
// nothing can be read: then nothing is refused.
[[nodiscard]] std::optional<double> available_memory_bytes();

// "2.9 TB", "512 MB", "1.2 kB" (decimal units).
[[nodiscard]] std::string format_bytes(double bytes);

// The message refusing `estimate`, or empty when it fits in `available`.
// "INPUT needs about X (largest: ...), more than this machine's Y of memory".
[[nodiscard]] std::string memory_refusal(const MemoryEstimate& estimate, const std::string& input,
                                         std::optional<double> available);

}  // namespace odeval::runs

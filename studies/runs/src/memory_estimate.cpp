#include <odeval/core/force.hpp>
#include <odeval/core/number_text.hpp>
#include <odeval/runs/memory_estimate.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace odeval::runs {

using execution::IntegratorChoice;
using references::default_reference;

namespace {

constexpr double kReal = sizeof(Real);
// A State: 6 reals a particle (positions, then velocities).
double state_bytes(Index particles) { return 6 * kReal * static_cast<double>(particles); }

// A table cell, held at once as a Cell (a std::variant with a std::string:
// 40 bytes), as a JSON value in its row object (value, map node and column
// name: about 110) and as dumped JSON text (about 40); the CSV and Markdown
// texts are built and written one at a time, after the JSON.
constexpr double kTableCell = 200;

std::string particles_text(const Problem& p) {
  return std::to_string(p.system.size()) + (p.system.size() == 1 ? " particle" : " particles");
}

// The 3 x 3 blocks of the force Jacobian: counted through a sink that keeps
// nothing (one pass over the forces; no allocation).
struct BlockCount final : JacobianSink {
  double off_diagonal = 0;
  void add_position_block(Index row, Index col, const Mat3&) override { off_diagonal += row != col; }
  void add_velocity_block(Index, Index, const Mat3&) override {}
  void add_blocks(Index row, Index col, const Mat3&, const Mat3&) override { off_diagonal += row != col; }
  void add_pair_blocks(Index, Index, const Mat3&, const Mat3*) override { off_diagonal += 2; }
};

// Blocks of the Jacobian: one per particle (the diagonal) and the
// off-diagonal ones of the interactions (an upper bound: a pair coupled by
// two forces is counted twice).
double jacobian_blocks(const Problem& p) {
  BlockCount count;
  p.system.add_jacobian(p.t0, p.initial, count);
  return static_cast<double>(p.system.size()) + count.off_diagonal;
}

bool is_implicit(const std::string& integrator) { return integrator.rfind("implicit", 0) == 0; }

std::string reference_name(const Problem& p, const std::string& reference) {
  return reference.empty() ? default_reference(p) : reference;
}

}  // namespace

void MemoryEstimate::add(std::string what, double bytes) {
  if (bytes > 0) terms.push_back({std::move(what), bytes});
}

void MemoryEstimate::add(const MemoryEstimate& other) {
  terms.insert(terms.end(), other.terms.begin(), other.terms.end());
}

double MemoryEstimate::total() const {
  double sum = 0;
  for (const auto& t : terms) sum += t.bytes;
  return sum;
}

std::string MemoryEstimate::largest(std::size_t count) const {
  std::vector<MemoryTerm> sorted = terms;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.bytes > b.bytes; });
  std::string out;
  for (std::size_t i = 0; i < std::min(count, sorted.size()); ++i) {
    if (i) out += "; ";
    out += sorted[i].what + ": " + format_bytes(sorted[i].bytes);
  }
  return out;
}

MemoryEstimate integration_memory(const Problem& p, const std::string& integrator) {
  MemoryEstimate e;
  const Index n = p.system.size();
  if (!is_implicit(integrator)) {
    // The state and at most three more (rk4's stage and sum, a half-state
    // of accelerations; the others fewer).
    e.add(p.name + ": " + integrator + " state and stages, " + particles_text(p), 4 * state_bytes(n));
    return e;
  }
  // The Newton velocity step keeps about twelve 3N vectors.
  e.add(p.name + ": " + integrator + " Newton vectors, " + particles_text(p), 6 * state_bytes(n));
  const double dim = 3 * static_cast<double>(n);
  if (n <= 100) {  // StepMatrix::kDenseLimit: the dense matrix and its LU
    e.add(p.name + ": " + integrator + " dense step matrix and LU (" + number_text(dim, 3) + " x " +
              number_text(dim, 3) + ")",
          2 * dim * dim * kReal);
  } else {
    // 3 x 3 blocks of reals with an index each, the same values again as
    // an Eigen sparse matrix (value and row index) for the factorisation,
    // and its LU factors counted at the matrix's own size (fill-in left out).
    const double blocks = jacobian_blocks(p);
    e.add(p.name + ": " + integrator + " block-sparse step matrix, sparse copy and LU (" + number_text(blocks, 3) +
              " blocks)",
          blocks * (9 * kReal + 8) + 2 * blocks * 9 * (kReal + 4));
  }
  return e;
}

MemoryEstimate reference_memory(const Problem& p, const std::string& reference, std::size_t outputs,
                                bool measure_error) {
  MemoryEstimate e;
  const std::string name = reference_name(p, reference);
  const Index n = p.system.size();
  const double state = state_bytes(n);
  // The solution at every output time, and a second copy while it is
  // measured (the measuring solution) or serialised into the cache.
  e.add(p.name + ": " + name + " reference, " + number_text(static_cast<double>(outputs), 3) + " states of " +
            particles_text(p),
        2 * static_cast<double>(outputs) * (state + kReal));
  const double dim = 6 * static_cast<double>(n);
  if (name == "closed-form") return e;
  if (name == "cvode-adams") {
    // Nordsieck history of order up to 12 and CVODE's work vectors.
    e.add(p.name + ": cvode-adams work vectors", 22 * state);
  } else if (name == "cvode-bdf") {
    e.add(p.name + ": cvode-bdf work vectors", 16 * state);
    if (n <= 100) {  // defaults::kDenseMaxParticles: J and the Newton matrix
      e.add(p.name + ": cvode-bdf dense Jacobian and Newton matrix (" + number_text(dim, 3) + " x " +
                number_text(dim, 3) + ")",
            2 * dim * dim * kReal);
    } else {
      // Two 3 x 3 blocks (d/dx, d/dv) per Jacobian block and the explicit
      // diagonal, as triplets, an Eigen sparse matrix and SUNDIALS' (KLU's
      // factors: fill-in left out).
      const double nonzeros = 18 * jacobian_blocks(p) + dim;
      e.add(p.name + ": cvode-bdf sparse Jacobian (" + number_text(nonzeros, 3) + " nonzeros)",
            nonzeros * (16 + 3 * (kReal + 4)));
    }
  } else if (name == "gsl-msbdf") {
    e.add(p.name + ": gsl-msbdf work vectors", 20 * state);
    // The Jacobian, the Newton matrix and its LU, dense.
    e.add(p.name + ": gsl-msbdf dense Jacobian and Newton matrices (" + number_text(dim, 3) + " x " +
              number_text(dim, 3) + ")",
          4 * dim * dim * kReal);
  } else if (name == "rkf78-long-double") {
    // 13 stages, the error estimate, y and its copies, in 16-byte long doubles,
    // and the system's forces in long double.
    e.add(p.name + ": rkf78-long-double stages and work vectors", 2 * 20 * state);
  } else {
    // gsl-rk8pd's 13 stages (rkf45 fewer), the error estimate, y and its copies.
    e.add(p.name + ": " + name + " stages and work vectors", 20 * state);
  }
  if (measure_error && name != "closed-form") {
    // The measuring solver's work vectors (its solution is the copy counted above).
    e.add(reference_memory(p, "rkf78-long-double", 0, false));
  }
  return e;
}

namespace {

// The `jobs` largest cases at once: the largest case times jobs (an upper
// estimate: the cases on the other threads are at most as large).
void add_cases(MemoryEstimate& e, const std::vector<MemoryEstimate>& cases, unsigned jobs) {
  const MemoryEstimate* largest = nullptr;
  for (const auto& c : cases) {
    if (!largest || c.total() > largest->total()) largest = &c;
  }
  if (!largest) return;
  for (const auto& t : largest->terms) {
    e.add(t.what + (jobs > 1 ? " (x " + std::to_string(jobs) + " jobs)" : std::string()), t.bytes * std::max(1u, jobs));
  }
}

}  // namespace

MemoryEstimate convergence_memory(const std::vector<Problem>& problems,
                                  const std::vector<IntegratorChoice>& integrators, const ConvergenceSettings& settings,
                                  unsigned jobs) {
  MemoryEstimate e;
  std::vector<MemoryEstimate> cases;
  for (const auto& p : problems) {
    const Real t_end = settings.t_end ? *settings.t_end : p.run.t_end;
    const double outputs = std::max(0.0, std::floor((t_end - p.t0) / p.run.output_interval));
    // Every problem's reference is kept for the whole study.
    e.add(reference_memory(p, settings.reference, static_cast<std::size_t>(std::min(outputs, 1e18)), true));
    for (const auto& i : integrators) cases.push_back(integration_memory(p, i.name));
  }
  add_cases(e, cases, jobs);
  return e;
}

MemoryEstimate drift_memory(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                            const DriftSettings& settings, unsigned jobs) {
  MemoryEstimate e;
  std::vector<MemoryEstimate> cases;
  const std::size_t dts = std::max<std::size_t>(1, settings.dts.size());
  for (const auto& p : problems) {
    if (settings.position_error && p.run.drift_position_error) {
      // One reference per dt, at the run's sample times, kept while the
      // cases run.
      for (std::size_t k = 0; k < dts; ++k) {
        e.add(reference_memory(p, settings.reference, static_cast<std::size_t>(settings.samples), false));
      }
    }
    for (const auto& i : integrators) cases.push_back(integration_memory(p, i.name));
  }
  add_cases(e, cases, jobs);
  return e;
}

MemoryEstimate stability_memory(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                                unsigned jobs) {
  MemoryEstimate e;
  std::vector<MemoryEstimate> cases;
  for (const auto& p : problems) {
    for (const auto& i : integrators) cases.push_back(integration_memory(p, i.name));
  }
  add_cases(e, cases, jobs);
  return e;
}

MemoryEstimate trajectories_memory(const std::vector<Problem>& problems,
                                   const std::vector<IntegratorChoice>& integrators, int samples) {
  MemoryEstimate e;
  Index widest = 0;
  for (const auto& p : problems) widest = std::max(widest, p.system.size());
  const double rows = static_cast<double>(problems.size()) * static_cast<double>(integrators.size() + 1) * samples;
  const double cells = rows * (4 + 6 * static_cast<double>(widest));
  e.add("trajectories table, " + number_text(rows, 3) + " rows of " +
            number_text(6 * static_cast<double>(widest) + 4, 3) + " cells",
        cells * kTableCell);
  return e;
}

std::optional<double> available_memory_bytes() {
  if (const char* forced = std::getenv("ODEVAL_MEMORY_BYTES")) {
    char* end = nullptr;
    const double v = std::strtod(forced, &end);
    if (end != forced && std::isfinite(v) && v > 0) return v;
  }
  std::optional<double> limit;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) limit = static_cast<double>(pages) * static_cast<double>(page);
  // A container's limit: cgroup v2's memory.max ("max": none), or v1's
  // limit_in_bytes (a huge number: none).
  for (const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    double v = 0;
    if (in >> v && v > 0 && (!limit || v < *limit)) limit = v;
  }
  return limit;
}

std::string format_bytes(double bytes) {
  static constexpr const char* kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  std::size_t unit = 0;
  while (bytes >= 1000 && unit + 1 < std::size(kUnits)) {
    bytes /= 1000;
    ++unit;
  }
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(unit == 0 ? 0 : 1);
  out << bytes << " " << kUnits[unit];
  return out.str();
}

std::string memory_refusal(const MemoryEstimate& estimate, const std::string& input, std::optional<double> available) {
  const double total = estimate.total();
  if (!available || total <= *available) return {};
  return input + " needs about " + format_bytes(total) + " (" + estimate.largest() + "), more than this machine's " +
         format_bytes(*available) + " of memory";
}

}  // namespace odeval::runs

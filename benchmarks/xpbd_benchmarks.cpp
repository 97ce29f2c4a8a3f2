// The core's xpbd on the cloths' edge-list springs, driven as the studies
// drive it (one virtual step() per iteration), at several substeps x
// iterations, and with the springs in four orders:
//   core/xpbd:substeps=S,iterations=N/<case>                    the case's order
//   core/xpbd:substeps=S,iterations=N+springs-by-family/<case>  one family after another
//   core/xpbd:substeps=S,iterations=N+springs-coloured/<case>   one colour after another
//   core/xpbd:substeps=S,iterations=N+springs-shuffled/<case>   a fixed random permutation
// A sweep's projection reads the positions the previous ones wrote, so the
// order sets both how far apart in memory consecutive springs are and how
// many of them wait for the one before (a colour's springs share no particle).
// Besides the usual counters each row reports particle_sweep, seconds per
// particle and constraint sweep (time / (steps particles substeps
// iterations)): one sweep visits every spring once, as the raw loop's force
// pass does once a particle-step, so the two compare spring for spring.

#include "measurement.hpp"
#include "registration.hpp"

#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrator_catalog.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace odeval::bench {

namespace {

// cloth16 for bench.smoke (which runs every family on its smallest case).
constexpr std::array<std::string_view, 3> kCases = {"cloth16", "cloth64", "cloth256"};

struct Setting {
  int substeps;
  int iterations;
};
// The default study's two (one substep of ten sweeps, ten substeps of one:
// the same work), the least work, and a middle one.
constexpr std::array<Setting, 4> kSettings = {{{1, 10}, {10, 1}, {1, 1}, {4, 4}}};
// The spring orders are compared at the default study's two settings.
constexpr std::array<Setting, 2> kOrderSettings = {{{1, 10}, {10, 1}}};

enum class SpringOrder { as_built, by_family, coloured, shuffled };

// Fixed, so that the shuffled order is the same in every run.
constexpr std::uint32_t kShuffleSeed = 20261223;

std::string xpbd_name(Setting s) {
  return "xpbd:substeps=" + std::to_string(s.substeps) + ",iterations=" + std::to_string(s.iterations);
}

std::string_view order_suffix(SpringOrder order) {
  switch (order) {
    case SpringOrder::as_built:
      return "";
    case SpringOrder::by_family:
      return "+springs-by-family";
    case SpringOrder::coloured:
      return "+springs-coloured";
    case SpringOrder::shuffled:
      return "+springs-shuffled";
  }
  return "";
}

// The springs of a cloth's edge list (cell by cell, each cell's families in
// turn) regrouped family by family, each family keeping its cell order. A
// family is the spring's grid offset, read from the particle indices.
std::vector<Spring> by_family(const std::vector<Spring>& springs) {
  std::vector<std::pair<Index, Spring>> keyed;
  keyed.reserve(springs.size());
  std::vector<Index> offsets;  // in the order of first appearance
  for (const Spring& s : springs) {
    const Index offset = s.j - s.i;
    auto it = std::find(offsets.begin(), offsets.end(), offset);
    if (it == offsets.end()) it = offsets.insert(offsets.end(), offset);
    keyed.emplace_back(it - offsets.begin(), s);
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Spring> out;
  out.reserve(springs.size());
  for (const auto& [family, s] : keyed) out.push_back(s);
  return out;
}

// A greedy edge colouring in the case's order (each spring takes the lowest
// colour neither of its particles has yet), then the springs colour by
// colour, each colour in the case's order: no two springs of a colour share a
// particle. A grid of degree 8 needs at most 15 colours.
std::vector<Spring> coloured(const std::vector<Spring>& springs, Index particles) {
  constexpr int kMaxColours = 32;
  std::vector<std::uint32_t> used(static_cast<std::size_t>(particles), 0);
  std::vector<std::pair<int, Spring>> keyed;
  keyed.reserve(springs.size());
  for (const Spring& s : springs) {
    std::uint32_t& ui = used[static_cast<std::size_t>(s.i)];
    std::uint32_t& uj = used[static_cast<std::size_t>(s.j)];
    const std::uint32_t taken = ui | uj;
    int colour = 0;
    while (colour < kMaxColours && (taken >> colour & 1U) != 0) ++colour;
    if (colour == kMaxColours) throw std::invalid_argument("xpbd benchmark: a particle with more than 31 springs");
    ui |= 1U << colour;
    uj |= 1U << colour;
    keyed.emplace_back(colour, s);
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Spring> out;
  out.reserve(springs.size());
  for (const auto& [colour, s] : keyed) out.push_back(s);
  return out;
}

// Fisher-Yates with std::mt19937, whose sequence the standard fixes; the
// index is taken from the top bits of a 32 x 32 -> 64 bit product rather
// than by std::shuffle or std::uniform_int_distribution, whose mappings are
// the library's own, so that the order is the same with every compiler.
std::vector<Spring> shuffled(std::vector<Spring> springs) {
  std::mt19937 engine(kShuffleSeed);
  for (std::size_t k = springs.size(); k > 1; --k) {
    const auto pick = static_cast<std::size_t>((static_cast<std::uint64_t>(engine()) * k) >> 32);
    std::swap(springs[k - 1], springs[pick]);
  }
  return springs;
}

bool same_springs(std::vector<Spring> a, std::vector<Spring> b) {
  const auto key = [](const Spring& s) { return std::tie(s.i, s.j, s.stiffness, s.rest_length, s.damping); };
  const auto less = [&key](const Spring& x, const Spring& y) { return key(x) < key(y); };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [&key](const Spring& x, const Spring& y) { return key(x) == key(y); });
}

// The case's system with its springs (the first force, a SpringNetwork) in
// the given order and its other forces as they are. Throws
// std::invalid_argument on a case whose first force is not an edge list.
ParticleSystem with_spring_order(const BenchCase& c, SpringOrder order) {
  const auto* network = dynamic_cast<const SpringNetwork*>(c.system.forces().at(0).get());
  if (network == nullptr) {
    throw std::invalid_argument("xpbd benchmark on '" + c.name + "': expected an edge list (SpringNetwork) first");
  }
  const std::vector<Spring>& springs = network->springs();
  std::vector<Spring> reordered = order == SpringOrder::by_family  ? by_family(springs)
                                  : order == SpringOrder::coloured ? coloured(springs, c.system.size())
                                                                   : shuffled(springs);
  if (!same_springs(springs, reordered)) {
    throw std::logic_error("xpbd benchmark on '" + c.name + "': the reordered springs are not the case's");
  }
  std::vector<bool> pinned(static_cast<std::size_t>(c.system.size()));
  for (Index i = 0; i < c.system.size(); ++i) pinned[static_cast<std::size_t>(i)] = c.system.pinned(i);
  ParticleSystem out(c.system.masses(), pinned);
  out.add(std::make_shared<SpringNetwork>(std::move(reordered), c.system.size()));
  for (std::size_t f = 1; f < c.system.forces().size(); ++f) out.add(c.system.forces()[f]);
  return out;
}

void step_xpbd(benchmark::State& state, const BenchCase& c, const ParticleSystem& system, Setting setting) {
  const std::unique_ptr<Integrator> integrator = make_integrator(xpbd_name(setting));
  State s = c.initial;
  std::int64_t since_restart = 0;
  for (auto _ : state) {
    if (since_restart == kStepsBetweenRestarts) {
      s = c.initial;  // same size: no allocation
      integrator->reset();
      since_restart = 0;
    }
    integrator->step(system, s, static_cast<Real>(since_restart) * c.dt, c.dt);
    ++since_restart;
    benchmark::DoNotOptimize(s.data().data());
  }
  const auto particles = static_cast<std::size_t>(system.size());
  report_particle_costs(state, particles, integrator->force_evaluations());
  using benchmark::Counter;
  const double sweeps = static_cast<double>(setting.substeps) * static_cast<double>(setting.iterations);
  state.counters["particle_sweep"] =
      Counter(static_cast<double>(particles) * sweeps, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["sweeps_per_step"] = Counter(sweeps);
}

void register_xpbd(CaseLibrary& cases, std::string_view case_name, Setting setting, SpringOrder order) {
  register_case(cases, "core/" + xpbd_name(setting) + std::string(order_suffix(order)), case_name,
                [setting, order](benchmark::State& state, const BenchCase& c) {
                  if (order == SpringOrder::as_built) {
                    step_xpbd(state, c, c.system, setting);
                  } else {
                    const ParticleSystem system = with_spring_order(c, order);
                    step_xpbd(state, c, system, setting);
                  }
                });
}

}  // namespace

void register_xpbd_benchmarks(CaseLibrary& cases) {
  for (const auto c : kCases) {
    for (const Setting s : kSettings) register_xpbd(cases, c, s, SpringOrder::as_built);
    for (const Setting s : kOrderSettings) {
      register_xpbd(cases, c, s, SpringOrder::by_family);
      register_xpbd(cases, c, s, SpringOrder::coloured);
      register_xpbd(cases, c, s, SpringOrder::shuffled);
    }
  }
}

}  // namespace odeval::bench

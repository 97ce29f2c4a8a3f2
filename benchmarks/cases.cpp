#include "cases.hpp"

#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/catalog.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace odeval::bench {

namespace {

constexpr std::string_view kUndampedSuffix = "-undamped";
constexpr std::string_view kGridSuffix = "-grid";
// The grid kernel on the baseline instruction set where the default would
// take AVX2: cloth64-grid-sse2 against cloth64-grid.
constexpr std::string_view kBaselineSuffix = "-sse2";
// Rounding of a few springs' worth of sums; a wrong edge or sign is O(1).
// On the grid cases this is also the stencil kernel's agreement with the
// edge loop (another order of summation).
constexpr double kPlainCopyTolerance = 1e-13;
constexpr std::string_view kFloatSuffix = "-float";
// The float case against its double case at the probe state, relative to the
// largest acceleration. Rounding a coordinate (up to the cloth's side L) to
// float moves it by up to 6e-8 L, a spring's length by about 2e-7 L, against
// the probe's stretches of about 1e-3 L (and 1e-3 / 255 L spacing on the
// largest cloth: the direction by 5e-5): about 1e-4 of a spring's force. A
// wrong spring, sign or parameter is O(1).
constexpr double kFloatCopyTolerance = 1e-2;

int trailing_number(std::string_view text, std::string_view prefix) {
  int value = 0;
  const char* first = text.data() + prefix.size();
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc{} || end != last || value <= 0) {
    throw std::invalid_argument("benchmark case '" + std::string(text) + "': expected " + std::string(prefix) + "N");
  }
  return value;
}

// The system with its first force (the springs) replaced by `springs`.
ParticleSystem with_springs(const ParticleSystem& system, std::shared_ptr<const Force> springs) {
  std::vector<bool> pinned(static_cast<std::size_t>(system.size()));
  for (Index i = 0; i < system.size(); ++i) pinned[static_cast<std::size_t>(i)] = system.pinned(i);
  ParticleSystem out(system.masses(), pinned);
  out.add(std::move(springs));
  for (std::size_t f = 1; f < system.forces().size(); ++f) out.add(system.forces()[f]);
  return out;
}

// The built-in cloth holds a GridSprings (the stencil kernel); the plain
// cases take its springs as the generic edge list, the SpringNetwork of its
// edges (the same springs in the order the cloth used to build them).
ParticleSystem as_edge_list(const ParticleSystem& system) {
  const auto* grid = dynamic_cast<const GridSprings*>(system.forces().at(0).get());
  if (grid == nullptr) return system;
  return with_springs(system, std::make_shared<SpringNetwork>(grid->edges(), system.size()));
}

// The same particles, gravity and springs with every spring's damping set to 0.
ParticleSystem without_damping(const ParticleSystem& system, const State& initial) {
  if (const auto* grid = dynamic_cast<const GridSprings*>(system.forces().at(0).get())) {
    std::vector<GridSpringFamily> families = grid->families();
    for (GridSpringFamily& f : families) f.damping = 0;
    return with_springs(system,
                        std::make_shared<GridSprings>(grid->nx(), grid->ny(), std::move(families), initial.x()));
  }
  const auto& network = dynamic_cast<const SpringNetwork&>(*system.forces().at(0));
  std::vector<Spring> springs = network.springs();
  for (Spring& s : springs) s.damping = 0;
  return with_springs(system, std::make_shared<SpringNetwork>(std::move(springs), system.size()));
}

// The same grid springs on another instruction set.
ParticleSystem with_kernel(const ParticleSystem& system, const State& initial, GridKernel kernel) {
  const auto& grid = dynamic_cast<const GridSprings&>(*system.forces().at(0));
  return with_springs(system,
                      std::make_shared<GridSprings>(grid.nx(), grid.ny(), grid.families(), initial.x(), kernel));
}

// Where the springs are stretched and moving: the initial cloth is at rest at
// its rest lengths, where every spring force is zero.
State probe_state(const BenchCase& c) {
  State probe = c.initial;
  for (Index i = 0; i < probe.size(); ++i) {
    const Real phase = static_cast<Real>(i);
    probe.x().col(i) += Real{1e-3} * Vec3(std::sin(phase), std::cos(2 * phase), std::sin(3 * phase));
    probe.v().col(i) = Vec3(std::cos(phase), std::sin(2 * phase), std::cos(3 * phase));
  }
  c.system.hold_pinned(probe);
  return probe;
}

BenchCase spring_case(std::string_view name) {
  const bool undamped = name.ends_with(kUndampedSuffix);
  std::string_view base = undamped ? name.substr(0, name.size() - kUndampedSuffix.size()) : name;
  const bool baseline = base.ends_with(kBaselineSuffix);
  if (baseline) base.remove_suffix(kBaselineSuffix.size());
  const bool grid = base.ends_with(kGridSuffix);
  if (grid) base.remove_suffix(kGridSuffix.size());
  Problem problem =
      base == "rope" ? make_problem("rope") : make_problem("cloth", {.cloth_size = trailing_number(base, "cloth")});
  if (grid && dynamic_cast<const GridSprings*>(problem.system.forces().at(0).get()) == nullptr) {
    throw std::invalid_argument("benchmark case '" + std::string(name) + "': " + std::string(base) +
                                " has no grid springs");
  }
  if (baseline && !grid) {
    throw std::invalid_argument("benchmark case '" + std::string(name) + "': " + std::string(kBaselineSuffix) +
                                " needs " + std::string(kGridSuffix));
  }
  ParticleSystem system = grid ? problem.system : as_edge_list(problem.system);
  if (baseline) system = with_kernel(system, problem.initial, GridKernel::baseline);
  if (undamped) system = without_damping(system, problem.initial);
  BenchCase c{std::string(name), std::move(system), problem.initial, problem.run.drift_dt, std::nullopt};
  c.plain = plain_copy(c.system);
  const double discrepancy = plain_copy_discrepancy(c.system, *c.plain, probe_state(c));
  if (!(discrepancy <= kPlainCopyTolerance)) {
    throw std::invalid_argument("benchmark case '" + c.name +
                                "': the plain copy's accelerations differ from the core's by " +
                                std::to_string(discrepancy));
  }
  return c;
}

// Uniform in [lo, hi) from the top 53 bits: std::mt19937_64's sequence is fixed
// by the standard, std::uniform_real_distribution's mapping is not.
double uniform(std::mt19937_64& engine, double lo, double hi) {
  const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

// N equal bodies (total mass 1, G = 1) in the cube [-1, 1]^3 with small random
// velocities; Plummer softening 0.05 keeps close encounters from setting the
// step, dt = 1e-3 is far below the crossing time.
BenchCase nbody_case(std::string_view name) {
  const int n = trailing_number(name, "nbody");
  constexpr std::uint64_t kSeed = 20261213;
  std::mt19937_64 engine(kSeed);
  BenchCase c{std::string(name), ParticleSystem(VectorX::Constant(n, 1.0 / n)), State(n), 1e-3, std::nullopt};
  for (Index i = 0; i < n; ++i) {
    c.initial.x().col(i) = Vec3(uniform(engine, -1, 1), uniform(engine, -1, 1), uniform(engine, -1, 1));
    c.initial.v().col(i) = Vec3(uniform(engine, -0.1, 0.1), uniform(engine, -0.1, 0.1), uniform(engine, -0.1, 0.1));
  }
  c.system.add(std::make_shared<Gravitation>(1.0, 0.05));
  return c;
}

}  // namespace

FloatBenchCase make_float_case(std::string_view name, const BenchCase& double_case) {
  if (!name.ends_with(kFloatSuffix) || !double_case.plain) {
    throw std::invalid_argument("benchmark case '" + std::string(name) + "': expected a spring case and " +
                                std::string(kFloatSuffix));
  }
  FloatBenchCase c{std::string(name), scalar_cast<float>(double_case.system), scalar_cast<float>(double_case.initial),
                   static_cast<float>(double_case.dt)};
  const State probe = probe_state(double_case);
  const BasicState<float> probe_float = scalar_cast<float>(probe);
  Matrix3X a(3, probe.size());
  double_case.system.accelerations(0, probe.x(), probe.v(), a);
  Shapes<float>::Matrix3X a_float(3, probe.size());
  c.system.accelerations(0, probe_float.x(), probe_float.v(), a_float);
  const double scale = a.cwiseAbs().maxCoeff();
  const double discrepancy = (a - a_float.cast<double>()).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
  if (!(discrepancy <= kFloatCopyTolerance)) {
    throw std::invalid_argument("benchmark case '" + c.name + "': the float accelerations differ from the double " +
                                "ones by " + std::to_string(discrepancy) + " of the largest");
  }
  return c;
}

BenchCase make_case(std::string_view name) {
  if (name.starts_with("nbody")) return nbody_case(name);
  if (name.starts_with("cloth") || name.starts_with("rope")) return spring_case(name);
  throw std::invalid_argument("unknown benchmark case '" + std::string(name) + "'");
}

const BenchCase& CaseLibrary::get(std::string_view name) {
  auto it = cases_.find(name);
  if (it == cases_.end()) it = cases_.emplace(std::string(name), std::make_unique<BenchCase>(make_case(name))).first;
  return *it->second;
}

const FloatBenchCase& CaseLibrary::get_float(std::string_view name) {
  auto it = float_cases_.find(name);
  if (it == float_cases_.end()) {
    if (!name.ends_with(kFloatSuffix)) {
      throw std::invalid_argument("benchmark case '" + std::string(name) + "': expected a name ending in " +
                                  std::string(kFloatSuffix));
    }
    const BenchCase& double_case = get(name.substr(0, name.size() - kFloatSuffix.size()));
    it = float_cases_.emplace(std::string(name), std::make_unique<FloatBenchCase>(make_float_case(name, double_case)))
             .first;
  }
  return *it->second;
}

}  // namespace odeval::bench

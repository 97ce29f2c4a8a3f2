#include <odeval/problems/catalog.hpp>

#include <odeval/json_input/did_you_mean.hpp>
#include "builtin/builtin.hpp"

#include <stdexcept>
#include <vector>

namespace odeval {

namespace {

// Wraps a factory so that the problem it builds carries the catalog's name
// and description (one source for both).
ProblemEntry entry(std::string_view name, std::string_view description, Problem (*factory)(const ProblemOptions&)) {
  return {name, description, [name, description, factory](const ProblemOptions& options) {
            Problem p = factory(options);
            p.name = name;
            p.description = description;
            return p;
          }};
}

std::vector<std::string_view> names() {
  std::vector<std::string_view> out;
  for (const auto& e : problem_catalog()) out.push_back(e.name);
  return out;
}

}  // namespace

std::span<const ProblemEntry> problem_catalog() {
  using namespace builtin;
  // One line per problem.
  static const std::vector<ProblemEntry> catalog = {
      entry("spring", "one mass on an undamped spring to a pinned anchor (closed form)", spring),
      entry("spring-damped-under", "the spring with damping ratio 0.1 (closed form)", spring_damped_under),
      entry("spring-damped-critical", "the spring, critically damped (closed form)", spring_damped_critical),
      entry("spring-damped-over", "the spring with damping ratio 2 (closed form)", spring_damped_over),
      entry("spring-driven", "the spring driven by 0.3 cos(1.7 t + 0.25), off resonance (closed form)", spring_driven),
      entry("spring-driven-damped",
            "the driven spring with damping ratio 0.1: transient and steady state (closed form)", spring_driven_damped),
      entry("spring-pair", "two free masses on a damped spring, spinning in 3-D (momentum conserved)", spring_pair),
      entry("rope", "20 masses on damped springs, pinned at one end, swinging down under gravity", rope),
      entry("cloth", "n x n cloth (default 16) with structural and shear springs, two pinned corners, gravity", cloth),
      entry("cloth-stiff",
            "the cloth, 12 x 12 (fixed: --size is ignored), springs 1e5 N/m: explicit dt < frame time (1/60 s) / 100",
            cloth_stiff),
      entry("free-fall", "a body dropped from rest under uniform gravity (closed form)", free_fall),
      entry("projectile-drag", "a body thrown under gravity with linear drag (closed form)", projectile_drag),
      entry("kepler-circular", "two bodies of mass 1/2 on a circular orbit, G = 1 (closed form)", kepler_circular),
      entry("kepler-eccentric", "two bodies of mass 1/2 on an orbit of eccentricity 0.6, G = 1 (closed form)",
            kepler_eccentric),
      entry("figure-eight", "three equal masses on the Chenciner-Montgomery figure-eight choreography", figure_eight),
      entry("outer-solar-system", "the Sun and the five outer planets, Hairer-Lubich-Wanner data (days, AU)",
            outer_solar_system),
      entry("spring-stiff-chain",
            "7 unit masses in a line from a pinned anchor, undamped springs k = 1e6 down to 1 N/m (6 decades)",
            spring_stiff_chain),
  };
  return catalog;
}

Problem make_problem(std::string_view name, const ProblemOptions& options) {
  for (const auto& e : problem_catalog()) {
    if (e.name == name) return e.make(options);
  }
  const auto all = names();
  throw std::invalid_argument("unknown problem '" + std::string(name) + "'" + json_input::did_you_mean(name, all) +
                              " (expected one of: " + json_input::join_names(all) + ")");
}

std::string problem_names(std::string_view separator) { return json_input::join_names(names(), separator); }

}  // namespace odeval

#include "plain_springs.hpp"

#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>

#include <stdexcept>
#include <vector>

namespace odeval::bench {

PlainSpringSystem plain_copy(const ParticleSystem& system) {
  const auto& forces = system.forces();
  const auto* network = forces.size() == 2 ? dynamic_cast<const SpringNetwork*>(forces[0].get()) : nullptr;
  const auto* grid = forces.size() == 2 ? dynamic_cast<const GridSprings*>(forces[0].get()) : nullptr;
  const auto* gravity = forces.size() == 2 ? dynamic_cast<const UniformGravity*>(forces[1].get()) : nullptr;
  if ((network == nullptr && grid == nullptr) || gravity == nullptr) {
    throw std::invalid_argument("plain_copy: expected a SpringNetwork or a GridSprings, then a UniformGravity");
  }
  // A grid's springs as its edge list: the hand-written loop is the generic one.
  const std::vector<Spring> springs = network != nullptr ? network->springs() : grid->edges();
  PlainSpringSystem plain;
  plain.springs.reserve(springs.size());
  for (const Spring& s : springs) {
    plain.springs.push_back(
        {static_cast<std::size_t>(s.i), static_cast<std::size_t>(s.j), s.stiffness, s.rest_length, s.damping});
  }
  plain.mass.assign(system.masses().begin(), system.masses().end());
  plain.inverse_mass.assign(system.inverse_masses().begin(), system.inverse_masses().end());
  for (int c = 0; c < 3; ++c) plain.gravity[static_cast<std::size_t>(c)] = gravity->g()[c];
  return plain;
}

double plain_copy_discrepancy(const ParticleSystem& system, const PlainSpringSystem& plain, const State& state) {
  const Index n = system.size();
  Matrix3X core(3, n);
  system.accelerations(0, state.x(), state.v(), core);
  Matrix3X copy(3, n);
  plain_accelerations<true>(plain, state.x().data(), state.v().data(), copy.data());
  const double scale = core.cwiseAbs().maxCoeff();
  return (core - copy).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
}

}  // namespace odeval::bench

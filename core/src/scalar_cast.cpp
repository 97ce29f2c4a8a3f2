#include <odeval/core/forces/driven.hpp>
#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/core/scalar_cast.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace odeval {

namespace {

template <class T>
std::vector<BasicSpring<T>> cast_springs(const std::vector<Spring>& springs) {
  std::vector<BasicSpring<T>> out;
  out.reserve(springs.size());
  for (const Spring& s : springs) out.push_back({s.i, s.j, T(s.stiffness), T(s.rest_length), T(s.damping)});
  return out;
}

// One line per force of the core.
template <class T>
std::shared_ptr<const BasicForce<T>> cast_force(const Force& f, Index particles) {
  if (const auto* g = dynamic_cast<const UniformGravity*>(&f))
    return std::make_shared<BasicUniformGravity<T>>(g->g().template cast<T>());
  if (const auto* g = dynamic_cast<const Gravitation*>(&f))
    return std::make_shared<BasicGravitation<T>>(T(g->G()), T(g->softening()));
  if (const auto* d = dynamic_cast<const LinearDrag*>(&f))
    return std::make_shared<BasicLinearDrag<T>>(T(d->coefficient()));
  if (const auto* d = dynamic_cast<const DrivenForce*>(&f))
    return std::make_shared<BasicDrivenForce<T>>(d->driven(), d->amplitude().template cast<T>(), T(d->frequency()),
                                                 T(d->phase()), particles);
  if (const auto* s = dynamic_cast<const SpringNetwork*>(&f))
    return std::make_shared<BasicSpringNetwork<T>>(cast_springs<T>(s->springs()), particles);
  if (const auto* s = dynamic_cast<const GridSprings*>(&f)) {
    // The stencil kernel exists in float and double; in long double, the
    // same springs as an edge list.
    if constexpr (std::is_same_v<T, float>) return std::make_shared<BasicGridSprings<T>>(*s, s->kernel());
    return std::make_shared<BasicSpringNetwork<T>>(cast_springs<T>(s->edges()), particles);
  }
  throw std::invalid_argument("the force '" + f.describe() + "' has no evaluation in " + scalar_name<T>());
}

}  // namespace

template <class T>
BasicParticleSystem<T> scalar_cast(const ParticleSystem& system) {
  std::vector<bool> pinned(static_cast<std::size_t>(system.size()));
  for (Index i = 0; i < system.size(); ++i) pinned[static_cast<std::size_t>(i)] = system.pinned(i);
  BasicParticleSystem<T> out(system.masses().template cast<T>(), std::move(pinned));
  for (const auto& f : system.forces()) out.add(cast_force<T>(*f, system.size()));
  return out;
}

template <>
const char* scalar_name<float>() {
  return "float";
}
template <>
const char* scalar_name<double>() {
  return "double";
}
template <>
const char* scalar_name<long double>() {
  return "long double";
}

template BasicParticleSystem<float> scalar_cast<float>(const ParticleSystem&);
template BasicParticleSystem<long double> scalar_cast<long double>(const ParticleSystem&);

}  // namespace odeval

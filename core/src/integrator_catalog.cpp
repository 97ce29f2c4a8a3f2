#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/explicit_euler.hpp>
#include <odeval/core/integrators/forest_ruth.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_euler_linear.hpp>
#include <odeval/core/integrators/implicit_midpoint.hpp>
#include <odeval/core/integrators/rk4.hpp>
#include <odeval/core/integrators/symplectic_euler.hpp>
#include <odeval/core/integrators/symplectic_euler_x.hpp>
#include <odeval/core/integrators/velocity_verlet.hpp>

#include <stdexcept>
#include <vector>

namespace odeval {

namespace {

template <class T>
IntegratorEntry entry(std::string_view summary) {
  return {T{}.traits().name, summary, [] { return std::make_unique<T>(); }};
}

}  // namespace

std::span<const IntegratorEntry> integrator_catalog() {
  // One line per integrator.
  static const std::vector<IntegratorEntry> catalog = {
      entry<ExplicitEuler>("x += h v; v += h a(x, v) (order 1)"),
      entry<SymplecticEuler>("v += h a(x, v); x += h v, the course's loop (order 1, symplectic)"),
      entry<SymplecticEulerX>("x += h v; v += h a(x, v) with the new x (order 1, symplectic)"),
      entry<VelocityVerlet>("kick h/2, drift h, kick h/2 (order 2, symplectic)"),
      entry<RungeKutta4>("classical Runge-Kutta on (x, v) (order 4)"),
      entry<ForestRuth>("Forest-Ruth triple-jump composition of Verlet (order 4, symplectic)"),
      entry<ImplicitEuler>("backward Euler by Newton's method (order 1, L-stable, damps)"),
      entry<ImplicitMidpoint>("implicit midpoint rule by Newton's method (order 2, symplectic, A-stable)"),
      entry<ImplicitEulerLinear>("Baraff-Witkin linearised backward Euler, one solve a step (order 1)"),
  };
  return catalog;
}

std::unique_ptr<Integrator> make_integrator(std::string_view name) {
  for (const auto& e : integrator_catalog()) {
    if (e.name == name) return e.make();
  }
  throw std::invalid_argument("unknown integrator '" + std::string(name) + "'; expected one of: " + integrator_names());
}

std::string integrator_names(std::string_view separator) {
  std::string out;
  for (const auto& e : integrator_catalog()) {
    if (!out.empty()) out += separator;
    out += e.name;
  }
  return out;
}

}  // namespace odeval

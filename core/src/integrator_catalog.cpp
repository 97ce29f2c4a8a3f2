#include <odeval/core/integrator_catalog.hpp>
#include <odeval/core/integrators/explicit_euler.hpp>
#include <odeval/core/integrators/forest_ruth.hpp>
#include <odeval/core/integrators/implicit_euler.hpp>
#include <odeval/core/integrators/implicit_euler_linear.hpp>
#include <odeval/core/integrators/implicit_euler_linear_full.hpp>
#include <odeval/core/integrators/implicit_midpoint.hpp>
#include <odeval/core/integrators/rk4.hpp>
#include <odeval/core/integrators/symplectic_euler.hpp>
#include <odeval/core/integrators/symplectic_euler_x.hpp>
#include <odeval/core/integrators/velocity_verlet.hpp>

#include <stdexcept>
#include <vector>

namespace odeval {

namespace {

// A method in double only.
template <class T>
IntegratorEntry entry(std::string_view summary) {
  return {T{}.traits().name, summary, [] { return std::make_unique<T>(); }};
}

// A method written for any scalar: double, float and long double.
template <template <class> class T>
IntegratorEntry any_scalar(std::string_view summary) {
  IntegratorEntry e = entry<T<Real>>(summary);
  e.make_float = [] { return std::make_unique<T<float>>(); };
  e.make_long_double = [] { return std::make_unique<T<long double>>(); };
  return e;
}

}  // namespace

std::span<const IntegratorEntry> integrator_catalog() {
  // One line per integrator.
  static const std::vector<IntegratorEntry> catalog = {
      any_scalar<BasicExplicitEuler>("x += h v; v += h a(x, v) (order 1)"),
      any_scalar<BasicSymplecticEuler>("v += h a(x, v); x += h v, the course's loop (order 1, symplectic)"),
      any_scalar<BasicSymplecticEulerX>("x += h v; v += h a(x, v) with the new x (order 1, symplectic)"),
      any_scalar<BasicVelocityVerlet>("kick h/2, drift h, kick h/2 (order 2, symplectic)"),
      any_scalar<BasicRungeKutta4>("classical Runge-Kutta on (x, v) (order 4)"),
      any_scalar<BasicForestRuth>("Forest-Ruth triple-jump composition of Verlet (order 4, symplectic)"),
      entry<ImplicitEuler>("backward Euler by Newton's method (order 1, L-stable, damps)"),
      entry<ImplicitMidpoint>("implicit midpoint rule by Newton's method (order 2, symplectic, A-stable)"),
      entry<ImplicitEulerLinear>(
          "linearised backward Euler, one solve a step, with the definite part of df/dx (Choi-Ko 2002) (order 1)"),
      entry<ImplicitEulerLinearFull>(
          "linearised backward Euler, one solve a step, with Baraff-Witkin's full df/dx (may be indefinite) (order 1)"),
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

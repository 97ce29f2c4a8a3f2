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
#include <odeval/core/integrators/xpbd.hpp>

#include <charconv>
#include <stdexcept>
#include <string>
#include <system_error>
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

// A method for any scalar with parameters: T<S>::kName, T<S>::kParameters
// and a constructor from std::span<const int, kParameters.size()>.
template <template <class> class T>
IntegratorEntry with_parameters(std::string_view summary) {
  constexpr std::size_t n = T<Real>::kParameters.size();
  auto make = []<class S>(std::span<const int> values) -> std::unique_ptr<BasicIntegrator<S>> {
    return std::make_unique<T<S>>(std::span<const int, n>(values.data(), n));
  };
  IntegratorEntry e = any_scalar<T>(summary);
  e.name = T<Real>::kName;  // not T{}.traits().name: a view into a temporary's own string
  e.parameters = T<Real>::kParameters;
  e.make_with = [make](std::span<const int> v) { return make.template operator()<Real>(v); };
  e.make_float_with = [make](std::span<const int> v) { return make.template operator()<float>(v); };
  e.make_long_double_with = [make](std::span<const int> v) { return make.template operator()<long double>(v); };
  return e;
}

// "substeps (default 1), iterations (default 10)".
std::string describe_parameters(const IntegratorEntry& e) {
  std::string out;
  for (const IntegratorParameter& p : e.parameters) {
    if (!out.empty()) out += ", ";
    out += std::string(p.key) + " (default " + std::to_string(p.default_value) + ")";
  }
  return out;
}

// The values of `text` ("key=value,..."), in the order of e.parameters, the
// keys it leaves out at their defaults.
std::vector<int> parse_parameters(const IntegratorEntry& e, std::string_view full_name, std::string_view text) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("integrator '" + std::string(full_name) + "': " + why + "; " + std::string(e.name) +
                                " takes " + describe_parameters(e) + ", each an integer >= 1, as " +
                                std::string(e.name) + ":key=value,key=value");
  };
  std::vector<int> values;
  std::vector<bool> given(e.parameters.size(), false);
  for (const IntegratorParameter& p : e.parameters) values.push_back(p.default_value);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) fail("expected key=value, got '" + std::string(item) + "'");
    const std::string_view key = item.substr(0, eq);
    const std::string_view value = item.substr(eq + 1);
    std::size_t k = 0;
    while (k < e.parameters.size() && e.parameters[k].key != key) ++k;
    if (k == e.parameters.size()) fail("unknown parameter '" + std::string(key) + "'");
    if (given[k]) fail("parameter '" + std::string(key) + "' given twice");
    given[k] = true;
    int v = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || error != std::errc{} || end != value.data() + value.size() || v < 1) {
      fail(std::string(key) + ": expected an integer >= 1, got '" + std::string(value) + "'");
    }
    values[k] = v;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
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
      with_parameters<BasicXpbd>("extended position-based dynamics: springs as compliant constraints by Gauss-Seidel, "
                                 "xpbd:substeps=1,iterations=10 (order 1, damps)"),
  };
  return catalog;
}

ResolvedIntegrator resolve_integrator(std::string_view name) {
  const std::size_t colon = name.find(':');
  const std::string_view method = name.substr(0, colon);
  for (const auto& e : integrator_catalog()) {
    if (e.name != method) continue;
    if (colon == std::string_view::npos) return {std::string(e.name), e.make, e.make_float, e.make_long_double};
    if (e.parameters.empty()) {
      throw std::invalid_argument("integrator '" + std::string(name) + "': " + std::string(e.name) +
                                  " takes no parameters");
    }
    const std::vector<int> values = parse_parameters(e, name, name.substr(colon + 1));
    ResolvedIntegrator r;
    r.make = [make = e.make_with, values] { return make(values); };
    if (e.make_float_with) r.make_float = [make = e.make_float_with, values] { return make(values); };
    if (e.make_long_double_with) {
      r.make_long_double = [make = e.make_long_double_with, values] { return make(values); };
    }
    r.name = std::string(r.make()->traits().name);
    return r;
  }
  throw std::invalid_argument("unknown integrator '" + std::string(name) + "'; expected one of: " + integrator_names());
}

std::unique_ptr<Integrator> make_integrator(std::string_view name) { return resolve_integrator(name).make(); }

std::string integrator_names(std::string_view separator) {
  std::string out;
  for (const auto& e : integrator_catalog()) {
    if (!out.empty()) out += separator;
    out += e.name;
  }
  return out;
}

}  // namespace odeval

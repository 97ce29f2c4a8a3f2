#pragma once
// The built-in integrators, by name. The table is immutable: test-only or
// user-supplied integrators are passed to the studies as factories, never
// registered here.
//
// A method with parameters is named with them: "xpbd" takes its defaults,
// "xpbd:substeps=8,iterations=1" sets both and "xpbd:iterations=3" one (keys
// in any order, each at most once; values integers >= 1). The integrator's
// traits().name spells the name canonically, as the method defines it (xpbd:
// the bare name for the defaults, otherwise every key in the method's order).

#include <odeval/core/integrator.hpp>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace odeval {

template <class S>
using BasicIntegratorFactory = std::function<std::unique_ptr<BasicIntegrator<S>>()>;
using IntegratorFactory = BasicIntegratorFactory<Real>;

// A method with parameters, from their values in the order of its
// IntegratorEntry::parameters.
template <class S>
using BasicParameterisedFactory = std::function<std::unique_ptr<BasicIntegrator<S>>(std::span<const int> values)>;

struct IntegratorEntry {
  std::string_view name;
  std::string_view summary;
  IntegratorFactory make;  // with its parameters' defaults, if it has any
  // The same method in float and in long double; empty for the implicit
  // methods, whose Newton tolerances and linear algebra are double's.
  BasicIntegratorFactory<float> make_float{};
  BasicIntegratorFactory<long double> make_long_double{};
  // Its parameters (empty: it takes none) and the factories taking their
  // values, in each scalar where the method exists.
  std::span<const IntegratorParameter> parameters{};
  BasicParameterisedFactory<Real> make_with{};
  BasicParameterisedFactory<float> make_float_with{};
  BasicParameterisedFactory<long double> make_long_double_with{};
};

[[nodiscard]] std::span<const IntegratorEntry> integrator_catalog();

// A built-in method by its name with parameters: the canonical name (its
// traits().name) and the entry's factories bound to the values (empty where
// the entry's are).
struct ResolvedIntegrator {
  std::string name;
  IntegratorFactory make;
  BasicIntegratorFactory<float> make_float{};
  BasicIntegratorFactory<long double> make_long_double{};
};

// Throws std::invalid_argument naming `name` on an unknown method (listing
// the valid names), on parameters given to a method that takes none, and on
// an unknown or repeated key, a missing '=' or a value that is not an
// integer >= 1 (listing the method's keys and defaults).
[[nodiscard]] ResolvedIntegrator resolve_integrator(std::string_view name);

// resolve_integrator(name).make(): throws as it does.
[[nodiscard]] std::unique_ptr<Integrator> make_integrator(std::string_view name);

[[nodiscard]] std::string integrator_names(std::string_view separator = ", ");

}  // namespace odeval

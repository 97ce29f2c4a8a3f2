#pragma once
// The built-in integrators, by name. The table is immutable: test-only or
// user-supplied integrators are passed to the studies as factories, never
// registered here.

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

struct IntegratorEntry {
  std::string_view name;
  std::string_view summary;
  IntegratorFactory make;
  // The same method in float and in long double; empty for the implicit
  // methods, whose Newton tolerances and linear algebra are double's.
  BasicIntegratorFactory<float> make_float{};
  BasicIntegratorFactory<long double> make_long_double{};
};

[[nodiscard]] std::span<const IntegratorEntry> integrator_catalog();

// Throws std::invalid_argument listing the valid names when `name` is unknown.
[[nodiscard]] std::unique_ptr<Integrator> make_integrator(std::string_view name);

[[nodiscard]] std::string integrator_names(std::string_view separator = ", ");

}  // namespace odeval

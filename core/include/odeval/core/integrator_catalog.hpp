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

using IntegratorFactory = std::function<std::unique_ptr<Integrator>()>;

struct IntegratorEntry {
  std::string_view name;
  std::string_view summary;
  IntegratorFactory make;
};

[[nodiscard]] std::span<const IntegratorEntry> integrator_catalog();

// Throws std::invalid_argument listing the valid names when `name` is unknown.
[[nodiscard]] std::unique_ptr<Integrator> make_integrator(std::string_view name);

[[nodiscard]] std::string integrator_names(std::string_view separator = ", ");

}  // namespace odeval

#include <odeval/execution/study_inputs.hpp>

#include <array>
#include <string_view>

namespace odeval::execution {

namespace {

// Settings studied beside each method's defaults when no integrator is
// named. xpbd's defaults are 1 substep of 10 Gauss-Seidel iterations; 10
// substeps of 1 iteration do the same work a frame, and "small steps" claims
// they are the more accurate (docs/xpbd.md).
constexpr std::array<std::string_view, 1> kStudiedSettings = {"xpbd:substeps=10,iterations=1"};

IntegratorChoice choice(ResolvedIntegrator r) {
  return {std::move(r.name), std::move(r.make), std::move(r.make_float), std::move(r.make_long_double)};
}

}  // namespace

IntegratorChoice builtin_integrator(const std::string& name) { return choice(resolve_integrator(name)); }

std::vector<IntegratorChoice> all_builtin_integrators() {
  std::vector<IntegratorChoice> out;
  for (const auto& e : integrator_catalog()) {
    out.push_back({std::string(e.name), e.make, e.make_float, e.make_long_double});
    for (std::string_view s : kStudiedSettings) {
      if (s.substr(0, s.find(':')) == e.name) out.push_back(choice(resolve_integrator(s)));
    }
  }
  return out;
}

}  // namespace odeval::execution

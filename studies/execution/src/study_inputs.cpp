#include <odeval/execution/study_inputs.hpp>

namespace odeval::execution {

IntegratorChoice builtin_integrator(const std::string& name) {
  for (const auto& e : integrator_catalog()) {
    if (e.name == name) return {name, e.make, e.make_long_double};
  }
  (void)make_integrator(name);  // throws with the list of valid names
  return {};
}

std::vector<IntegratorChoice> all_builtin_integrators() {
  std::vector<IntegratorChoice> out;
  for (const auto& e : integrator_catalog()) out.push_back({std::string(e.name), e.make, e.make_long_double});
  return out;
}

}  // namespace odeval::execution

#include <odeval/gates/gates.hpp>

namespace odeval::gates {

using execution::IntegratorChoice;

namespace {

// The margin on a fitted order: the default gates' (docs/gates.md).
constexpr Real kOrderMargin = 0.2;

Gate gate(const std::string& problem, const std::string& integrator, GateMetric metric, std::string why) {
  Gate g;
  g.problem = problem;
  g.integrator = integrator;
  g.metric = metric;
  g.name = problem + "/" + integrator + "/" + to_string(metric);
  g.where = "claims of " + integrator;
  g.why = std::move(why);
  return g;
}

Gate order_gate(const std::string& problem, const std::string& integrator, int order, const std::string& system) {
  Gate g = gate(problem, integrator, GateMetric::order,
                "claimed order " + std::to_string(order) + " on a " + system + "; margin 0.2 on the fitted order");
  g.min = order - kOrderMargin;
  g.max = order + kOrderMargin;
  return g;
}

}  // namespace

GateFile claimed_gates(const std::vector<IntegratorChoice>& integrators) {
  GateFile file;
  file.source = "the gates of the integrators' claims";
  for (const auto& choice : integrators) {
    const IntegratorTraits t = choice.make()->traits();
    const std::string& name = choice.name;
    file.gates.push_back(order_gate("spring", name, t.order, "conservative system"));
    file.gates.push_back(order_gate("kepler-eccentric", name, t.order, "conservative system"));
    // A drive depends on t alone: the order stays, if every stage is
    // evaluated at its own time (the plugin ABI passes t to each).
    file.gates.push_back(order_gate("spring-driven", name, t.order, "system driven by a force of t"));
    file.gates.push_back(
        order_gate("spring-damped-under", name, t.order_velocity_dependent, "system with velocity-dependent forces"));
    if (!t.symplectic) continue;
    // The dt of the default gates' drift and momentum gates.
    Gate spring = gate("spring", name, GateMetric::drift_class,
                       "claimed symplectic: a modified energy within O(h^p) of E is conserved for exponentially long "
                       "times, so the energy error stays bounded over 300 periods (docs/drift.md)");
    spring.dt = 0.1;
    spring.expect = "bounded";
    Gate orbit = spring;
    orbit.problem = "kepler-eccentric";
    orbit.name = "kepler-eccentric/" + name + "/drift_class";
    orbit.dt = 0.02;
    Gate angular = gate("kepler-eccentric", name, GateMetric::angular_momentum_drift,
                        "claimed symplectic: symplectic (partitioned) Runge-Kutta and splitting methods conserve "
                        "quadratic invariants of the form x^T C p, the angular momentum of a central force among "
                        "them, to rounding (Hairer, Lubich and Wanner, Geometric Numerical Integration, IV.2)");
    angular.dt = 0.002;
    angular.max = 1e-10;
    file.gates.push_back(spring);
    file.gates.push_back(orbit);
    file.gates.push_back(angular);
  }
  return file;
}

}  // namespace odeval::gates

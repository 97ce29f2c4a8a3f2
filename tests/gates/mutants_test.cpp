// Mutation tests of the default gates: swap in an integrator or a force with a
// real-world slip and check that the gates which could see it fail, including
// the one the theory of the slip points at. Without this a gate whose bound
// is too loose, or whose run never reaches the code under test, passes
// silently forever. Each mutant runs only the gates that could see it, to
// keep the suite fast; the same subsets must pass with the real code, or a
// failure would prove nothing about the mutant.
#include "mutant_forces.hpp"
#include "mutant_integrators.hpp"

#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/gates/gate_run.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace odeval {

using execution::IntegratorChoice;
using execution::RunControl;
using gates::builtin_gate_environment;
using gates::default_gates;
using gates::Gate;
using gates::GateEnvironment;
using gates::GateFile;
using gates::GateReport;
using gates::GateResult;
using gates::run_gates;
namespace {

using ForceMap = std::function<std::shared_ptr<const Force>(const std::shared_ptr<const Force>&)>;

// The problem with each force replaced by map(force): the particles, the
// initial state, the scales and above all the closed form stay those of the
// real problem, so the mutated physics is measured against the real one.
Problem with_forces(Problem p, const ForceMap& map) {
  std::vector<bool> pinned;
  for (Index i = 0; i < p.system.size(); ++i) pinned.push_back(p.system.pinned(i));
  ParticleSystem mutated(p.system.masses(), std::move(pinned));
  for (const auto& f : p.system.forces()) mutated.add(map(f));
  p.system = std::move(mutated);
  return p;
}

GateEnvironment with_integrator(const std::string& name, IntegratorFactory make) {
  GateEnvironment env = builtin_gate_environment();
  const auto it =
      std::find_if(env.integrators.begin(), env.integrators.end(), [&](const auto& c) { return c.name == name; });
  if (it == env.integrators.end()) throw std::logic_error("no built-in integrator " + name + " to mutate");
  *it = IntegratorChoice{name, std::move(make)};
  return env;
}

GateEnvironment with_forces(ForceMap map) {
  GateEnvironment env = builtin_gate_environment();
  env.problem = [real = env.problem, map = std::move(map)](const std::string& name) {
    return with_forces(real(name), map);
  };
  return env;
}

// True when the problem has a force of any of the types F.
template <class... F>
bool has_force(const Problem& p) {
  const auto& forces = p.system.forces();
  return std::any_of(forces.begin(), forces.end(),
                     [](const auto& f) { return ((dynamic_cast<const F*>(f.get()) != nullptr) || ...); });
}

// The default gates `keep` selects, in double: the mutants are written in
// double only (no float form), and each is caught by the double gates; the
// float gates check the real methods' float forms.
GateFile default_gates_where(const std::function<bool(const Gate&)>& keep) {
  GateFile all = default_gates();
  GateFile out{all.source, {}};
  std::copy_if(all.gates.begin(), all.gates.end(), std::back_inserter(out.gates),
               [&](const Gate& g) { return g.precision == runs::Precision::double_precision && keep(g); });
  return out;
}

GateFile gates_of_integrator(const std::string& name) {
  return default_gates_where([&](const Gate& g) { return g.integrator == name; });
}

// Every gate on a problem built with a force of any of the types F,
// integrators and references alike.
template <class... F>
GateFile gates_on_problems_with() {
  const GateEnvironment real = builtin_gate_environment();
  std::set<std::string> gated;
  for (const Gate& g : default_gates().gates) gated.insert(g.problem);
  std::set<std::string> with_force;
  for (const std::string& name : gated) {
    if (has_force<F...>(real.problem(name))) with_force.insert(name);
  }
  return default_gates_where([&](const Gate& g) { return with_force.count(g.problem) != 0; });
}

struct Mutant {
  std::string name;
  std::function<GateFile()> gates;  // the gates that could see it
  std::function<GateEnvironment()> environment;
  std::string expected;  // the gate that the theory of the slip says must fail
};

// Names the parameter in test listings, which would otherwise show its bytes
// (pointers included, so the names would change from one build to the next).
void PrintTo(const Mutant& m, std::ostream* out) { *out << m.name; }

// A mutant integrator under a built-in's name, judged by that built-in's
// default gates.
Mutant integrator_mutant(std::string name, const std::string& integrator, IntegratorFactory make,
                         std::string expected) {
  return {std::move(name), [integrator] { return gates_of_integrator(integrator); },
          [integrator, make = std::move(make)] { return with_integrator(integrator, make); }, std::move(expected)};
}

std::vector<Mutant> mutants() {
  using mutants::RungeKutta4Slip;
  return {
      // The two symplectic Eulers in each other's place: the same error
      // magnitudes, the same stability limit, the opposite signs (of the
      // modified energy's h w^2 x v term, of free fall's error).
      integrator_mutant(
          "symplectic_euler_x_for_symplectic_euler", "symplectic-euler",
          [] { return make_integrator("symplectic-euler-x"); }, "spring/symplectic-euler/energy_change_mean"),
      integrator_mutant(
          "symplectic_euler_for_symplectic_euler_x", "symplectic-euler-x",
          [] { return make_integrator("symplectic-euler"); }, "spring/symplectic-euler-x/energy_change_mean"),
      // Symplectic Euler in explicit Euler's place: bounded, not exponential.
      integrator_mutant(
          "explicit_euler_new_velocity", "explicit-euler",
          [] { return std::make_unique<mutants::ExplicitEulerNewVelocity>(); },
          "spring/explicit-euler/drift_class/dt0.002"),
      integrator_mutant(
          "velocity_verlet_full_first_kick", "velocity-verlet",
          [] { return std::make_unique<mutants::VelocityVerletFullKick>(true); }, "spring/velocity-verlet/order"),
      integrator_mutant(
          "velocity_verlet_full_second_kick", "velocity-verlet",
          [] { return std::make_unique<mutants::VelocityVerletFullKick>(false); }, "spring/velocity-verlet/order"),
      // First order either way: only the error constant tells.
      integrator_mutant(
          "velocity_verlet_reused_force_with_damping", "velocity-verlet",
          [] { return std::make_unique<mutants::VelocityVerletReusedForce>(); },
          "spring-damped-under/velocity-verlet/position_error"),
      integrator_mutant(
          "rk4_first_weight_a_third", "rk4",
          [] { return std::make_unique<RungeKutta4Slip>(RungeKutta4Slip::Slip::first_weight_third); },
          "spring/rk4/order"),
      // Invisible without a force of t.
      integrator_mutant(
          "rk4_stage_time_at_start", "rk4",
          [] { return std::make_unique<RungeKutta4Slip>(RungeKutta4Slip::Slip::stage_time_at_start); },
          "spring-driven/rk4/order"),
      // XPBD's slips: judged by xpbd's gates (1 substep, 10 sweeps).
      integrator_mutant(
          "xpbd_without_compliance", "xpbd",
          [] { return std::make_unique<mutants::XpbdSlip>(mutants::XpbdSlip::Slip::no_compliance); },
          "spring/xpbd/energy_error"),
      integrator_mutant(
          "xpbd_multiplier_not_accumulated", "xpbd",
          [] { return std::make_unique<mutants::XpbdSlip>(mutants::XpbdSlip::Slip::multiplier_not_accumulated); },
          "spring/xpbd/order"),
      integrator_mutant(
          "xpbd_velocity_from_prediction", "xpbd",
          [] { return std::make_unique<mutants::XpbdSlip>(mutants::XpbdSlip::Slip::velocity_from_prediction); },
          "spring/xpbd/order"),
      integrator_mutant(
          "forest_ruth_verlet_coefficients", "forest-ruth",
          [] { return std::make_unique<mutants::ForestRuthVerletCoefficients>(); }, "spring/forest-ruth/order"),
      integrator_mutant(
          "backward_euler_start_force", "implicit-euler",
          [] { return std::make_unique<mutants::BackwardEulerStartForce>(); },
          "spring/implicit-euler/energy_change_mean"),
      // On the first-order form the midpoint rule moved to the end point,
      // y' = y + h f(t + h, y'), is backward Euler: it loses the energy the
      // midpoint rule keeps.
      integrator_mutant(
          "implicit_midpoint_at_the_end_point", "implicit-midpoint", [] { return make_integrator("implicit-euler"); },
          "spring/implicit-midpoint/energy_error"),
      // Explicit Euler's energy on the spring grows by (1 + h^2 w^2) a step.
      {"symplectic_euler_old_velocity", [] { return gates_of_integrator("symplectic-euler"); },
       [] {
         return with_integrator("symplectic-euler",
                                [] { return std::make_unique<mutants::SymplecticEulerOldVelocity>(); });
       },
       "spring/symplectic-euler/drift_class"},
      // Consistent with x'' = a / 2: the errors do not shrink with dt at all.
      {"velocity_verlet_without_second_kick", [] { return gates_of_integrator("velocity-verlet"); },
       [] {
         return with_integrator("velocity-verlet",
                                [] { return std::make_unique<mutants::VelocityVerletWithoutSecondKick>(); });
       },
       "spring/velocity-verlet/order"},
      // Exactly second order: the order gate's window [3.8, 4.2] is far off.
      {"rk4_wrong_weights", [] { return gates_of_integrator("rk4"); },
       [] {
         return with_integrator("rk4", [] {
           return std::make_unique<mutants::RungeKutta4Slip>(mutants::RungeKutta4Slip::Slip::weights_1_3_1_1);
         });
       },
       "spring/rk4/order"},
      // The closed form does not go through the force code: a reference that
      // solves the mutated equations well disagrees with it.
      // The cloths' springs are a GridSprings: mutated as their edge list.
      {"course_sign_spring", [] { return gates_on_problems_with<SpringNetwork, GridSprings>(); },
       [] {
         return with_forces([](const std::shared_ptr<const Force>& f) -> std::shared_ptr<const Force> {
           if (const auto* n = dynamic_cast<const SpringNetwork*>(f.get())) {
             return std::make_shared<mutants::CourseSignSpring>(n->springs());
           }
           if (const auto* g = dynamic_cast<const GridSprings*>(f.get())) {
             return std::make_shared<mutants::CourseSignSpring>(g->edges());
           }
           return f;
         });
       },
       "spring-damped-under/cvode-adams/reference_agreement"},
      // The total force no longer sums to zero.
      {"one_sided_gravitation", [] { return gates_on_problems_with<Gravitation>(); },
       [] {
         return with_forces([](const std::shared_ptr<const Force>& f) -> std::shared_ptr<const Force> {
           if (const auto* g = dynamic_cast<const Gravitation*>(f.get())) {
             return std::make_shared<mutants::OneSidedGravitation>(g->G(), g->softening());
           }
           return f;
         });
       },
       "kepler-eccentric/velocity-verlet/momentum_drift"},
  };
}

std::string line_of(const GateResult& r) {
  return r.gate.name + ": measured " + r.measured_text + ", bound " + r.bound_text +
         (r.detail.empty() ? "" : " (" + r.detail + ")");
}

std::vector<const GateResult*> failed(const GateReport& report) {
  std::vector<const GateResult*> out;
  for (const auto& r : report.results) {
    if (!r.pass) out.push_back(&r);
  }
  return out;
}

class DefaultGates : public ::testing::TestWithParam<Mutant> {};

TEST_P(DefaultGates, CatchTheMutant) {
  const Mutant& m = GetParam();
  const GateFile gates = m.gates();
  ASSERT_TRUE(std::any_of(gates.gates.begin(), gates.gates.end(), [&](const Gate& g) { return g.name == m.expected; }))
      << m.expected << " is not among the gates run on " << m.name;
  const GateReport report = run_gates(gates, m.environment(), RunControl{2});

  const std::vector<const GateResult*> caught = failed(report);
  std::string names;
  std::cout << m.name << ": " << caught.size() << " of " << report.results.size() << " gates caught it in "
            << report.seconds << " s\n";
  for (const GateResult* r : caught) {
    std::cout << "  " << line_of(*r) << "\n";
    names += (names.empty() ? "" : " ") + r->gate.name;
  }
  RecordProperty("caught_by", names);

  EXPECT_FALSE(caught.empty()) << "no default gate sees " << m.name;
  const bool expected_failed =
      std::any_of(caught.begin(), caught.end(), [&](const GateResult* r) { return r->gate.name == m.expected; });
  EXPECT_TRUE(expected_failed) << m.expected << " passed on " << m.name;
}

INSTANTIATE_TEST_SUITE_P(mutants, DefaultGates, ::testing::ValuesIn(mutants()),
                         [](const auto& info) { return info.param.name; });

// One run over the union of the subsets rather than one per mutant: ctest
// starts a process per test, so separate runs would repeat the cloth ladders
// that most subsets share, and a gate's verdict does not depend on which
// other gates run with it.
TEST(mutants, SubsetsPassWithTheRealCode) {
  std::set<std::string> names;
  for (const Mutant& m : mutants()) {
    for (const Gate& g : m.gates().gates) names.insert(g.name);
  }
  const GateFile gates = default_gates_where([&](const Gate& g) { return names.count(g.name) != 0; });
  const GateReport report = run_gates(gates, builtin_gate_environment(), RunControl{2});
  std::cout << report.results.size() << " gates in " << report.seconds << " s\n";
  for (const GateResult* r : failed(report)) ADD_FAILURE() << line_of(*r);
}

}  // namespace
}  // namespace odeval

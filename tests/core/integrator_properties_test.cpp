// Properties every integrator must have, checked over the whole catalog.
#include "support/systems.hpp"

#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <set>
#include <string_view>
#include <vector>

namespace odeval {
namespace {

// The orders and symplecticity of each scheme as implemented, from its theory
// (docs/integrators.md), written here independently of the code's traits():
// with velocity-dependent forces the splitting methods' explicit kicks make
// them first order.
struct Theory {
  int order;
  int order_velocity_dependent;
  bool symplectic;
};

const std::map<std::string_view, Theory>& theory_table() {
  static const std::map<std::string_view, Theory> table = {
      {"explicit-euler", {1, 1, false}},
      {"symplectic-euler", {1, 1, true}},
      {"symplectic-euler-x", {1, 1, true}},
      {"velocity-verlet", {2, 1, true}},
      {"rk4", {4, 4, false}},
      {"forest-ruth", {4, 1, true}},
      {"implicit-euler", {1, 1, false}},
      {"implicit-midpoint", {2, 2, true}},
      {"implicit-euler-linear", {1, 1, false}},
      {"implicit-euler-linear-full", {1, 1, false}},
      // Backward Euler for the springs, forward for the other forces: order 1
      // and dissipative either way (docs/xpbd.md).
      {"xpbd", {1, 1, false}},
  };
  return table;
}

class EveryIntegrator : public ::testing::TestWithParam<std::string_view> {
 protected:
  std::unique_ptr<Integrator> make() const { return make_integrator(GetParam()); }
};

TEST_P(EveryIntegrator, KeepsPinnedParticlesExactlyInPlace) {
  // A chain of 6 under gravity, pinned at both ends, with damping.
  const Index n = 6;
  ParticleSystem sys(VectorX::Constant(n, 0.1), {true, false, false, false, false, true});
  std::vector<Spring> springs;
  for (Index i = 0; i + 1 < n; ++i) springs.push_back({i, i + 1, 20.0, 0.2, 0.1});
  sys.add(std::make_shared<SpringNetwork>(springs, n));
  sys.add(std::make_shared<UniformGravity>());
  State s(n);
  for (Index i = 0; i < n; ++i) s.x().col(i) = Vec3(0.2 * static_cast<Real>(i), 0.3, -0.1);
  const State start = s;
  auto integrator = make();
  integrate(sys, *integrator, s, 0, 1e-3, 500);
  EXPECT_EQ(s.x().col(0), start.x().col(0));
  EXPECT_EQ(s.x().col(n - 1), start.x().col(n - 1));
  EXPECT_EQ(s.v().col(0), Vec3::Zero());
  EXPECT_EQ(s.v().col(n - 1), Vec3::Zero());
  EXPECT_GT((s.x().col(2) - start.x().col(2)).norm(), 1e-3);  // the free ones moved
}

TEST_P(EveryIntegrator, ConservesMomentumOfAFreeDampedPair) {
  VectorX m(2);
  m << 1.5, 0.5;
  ParticleSystem sys(m);
  sys.add(std::make_shared<SpringNetwork>(std::vector<Spring>{{0, 1, 30.0, 1.0, 0.8}}, 2));
  State s(2);
  s.x().col(0) = Vec3(0, 0, 0);
  s.x().col(1) = Vec3(1.3, 0.2, -0.4);
  s.v().col(0) = Vec3(0.3, -1, 0.5);
  s.v().col(1) = Vec3(-0.2, 2, 1);
  const Vec3 p0 = sys.momentum(s);
  const Real scale = m.sum() * 2.0;  // M V with V ~ 2 m/s
  auto integrator = make();
  Real worst = 0;
  integrate(sys, *integrator, s, 0, 1e-3, 5000, [&](std::int64_t, Real, const State& st) {
    worst = std::max(worst, (sys.momentum(st) - p0).norm() / scale);
    return true;
  });
  EXPECT_LE(worst, 1e-12);
}

TEST_P(EveryIntegrator, TraitsSayWhatTheTheoryGives) {
  const IntegratorTraits t = make()->traits();
  const auto theory = theory_table().find(GetParam());
  ASSERT_NE(theory, theory_table().end()) << GetParam() << " has no theory in this test";
  EXPECT_EQ(t.order, theory->second.order);
  EXPECT_EQ(t.order_velocity_dependent, theory->second.order_velocity_dependent);
  EXPECT_EQ(t.symplectic, theory->second.symplectic);
}

std::vector<std::string_view> catalog_names() {
  std::vector<std::string_view> names;
  for (const IntegratorEntry& e : integrator_catalog()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Catalog, EveryIntegrator, ::testing::ValuesIn(catalog_names()), [](const auto& info) {
  std::string name(info.param);
  for (char& c : name) c = (c == '-') ? '_' : c;
  return name;
});

TEST(IntegratorCatalog, EveryMethodHasItsTheoryInThisTest) {
  std::set<std::string_view> in_catalog, in_theory;
  for (const IntegratorEntry& e : integrator_catalog()) in_catalog.insert(e.name);
  for (const auto& [name, theory] : theory_table()) in_theory.insert(name);
  EXPECT_EQ(in_catalog, in_theory) << "a new integrator needs its theory (orders, symplecticity) in theory_table()";
}

TEST(VelocityVerlet, IsExactUnderConstantGravity) {
  ParticleSystem sys(VectorX::Ones(1));
  sys.add(std::make_shared<UniformGravity>());
  State s(1);
  const Vec3 x0(1, 20, -2), v0(3, 5, 0.5), g = UniformGravity::standard();
  s.x().col(0) = x0;
  s.v().col(0) = v0;
  auto vv = make_integrator("velocity-verlet");
  const Real h = 0.01;
  Real worst = 0;
  integrate(sys, *vv, s, 0, h, 1000, [&](std::int64_t, Real t, const State& st) {
    const Vec3 exact = x0 + v0 * t + g * (t * t / 2);
    worst = std::max(worst, (st.x().col(0) - exact).norm() / exact.norm());
    worst = std::max(worst, (st.v().col(0) - (v0 + g * t)).norm() / (v0 + g * t).norm());
    return true;
  });
  EXPECT_LE(worst, 1e-12);
}

// Constant gravity from rest: the Eulers' position error after n steps is
// exactly g h t / 2 (explicit Euler lags, symplectic Euler leads).
TEST(Euler, FreeFallErrorIsHalfGHT) {
  for (auto [name, sign] : {std::pair{"explicit-euler", -1.0}, std::pair{"symplectic-euler", 1.0}}) {
    ParticleSystem sys(VectorX::Ones(1));
    sys.add(std::make_shared<UniformGravity>());
    State s(1);
    auto integrator = make_integrator(name);
    const Real h = 0.01, t = 2.0;
    integrate(sys, *integrator, s, 0, h, 200);
    const Real exact = -9.81 * t * t / 2;
    EXPECT_NEAR(s.x()(1, 0) - exact, sign * (-9.81) * h * t / 2, 1e-11) << name;
  }
}

// Counts force evaluations through the system, independently of the
// integrator's own counter.
class CountingForce final : public Force {
 public:
  mutable std::atomic<int> calls{0};
  std::string describe() const override { return "counting"; }
  void accumulate(const ForceInput& in, Points f) const override {
    ++calls;
    f -= in.x;  // a = -x
  }
  Real potential_energy(const ForceInput&) const override { return 0; }
  void add_jacobian(const ForceInput&, JacobianSink&) const override {}
  Index jacobian_blocks(Index) const override { return 0; }
};

TEST(ForceEvaluations, PerStepMatchTheSchemes) {
  // After the first step (which may prime a cache), evaluations per step:
  const std::pair<const char*, int> expected[] = {
      {"explicit-euler", 1}, {"symplectic-euler", 1}, {"symplectic-euler-x", 1}, {"velocity-verlet", 1}, {"rk4", 4},
      {"forest-ruth", 3}};
  for (auto [name, per_step] : expected) {
    auto counter = std::make_shared<CountingForce>();
    ParticleSystem sys(VectorX::Ones(1));
    sys.add(counter);
    State s(1);
    s.x().col(0) = Vec3(1, 0, 0);
    auto integrator = make_integrator(name);
    integrator->step(sys, s, 0, 0.1);
    const int first = counter->calls;
    for (int k = 1; k <= 10; ++k) integrator->step(sys, s, 0.1 * k, 0.1);
    EXPECT_EQ(counter->calls - first, 10 * per_step) << name;
    EXPECT_EQ(integrator->force_evaluations(), static_cast<std::uint64_t>(counter->calls)) << name;
  }
}

}  // namespace
}  // namespace odeval

// No heap allocation inside the step loop: a study runs millions of steps,
// and an allocation per step would cost more than a small system's
// arithmetic. Counted, not timed: this executable interposes glibc's malloc
// family (which operator new and Eigen's aligned allocator both call) and
// counts the calls made while a test has the counter armed. Its own
// executable: the interposition applies to the whole program (and so it is
// not built with the sanitizers, which interpose malloc themselves).
#include "support/systems.hpp"

#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

// Armed only around the measured loop, and only on the test's thread
// (constant-initialised: reading it never allocates).
thread_local bool armed = false;
thread_local long allocations = 0;

void count() {
  if (armed) ++allocations;
}

}  // namespace

// glibc's own entry points, which the interposed functions forward to.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}

namespace odeval {
namespace {

// Counts the allocations of `steps` steps taken after `warm_up` steps (the
// first steps size the integrators' buffers, as they may).
long allocations_in_steps(const ParticleSystem& system, const State& initial, const std::string& name, Real h,
                          std::int64_t warm_up = 3, std::int64_t steps = 50) {
  auto integrator = make_integrator(name);
  State s = initial;
  const auto ignore = [](std::int64_t, Real, const State&) { return true; };
  (void)integrate(system, *integrator, s, 0, h, warm_up, ignore);
  allocations = 0;
  armed = true;
  const IntegrationOutcome out = integrate(system, *integrator, s, warm_up * h, h, steps, ignore);
  armed = false;
  EXPECT_FALSE(out.diverged) << out.failure;
  return allocations;
}

// A damped spring network under gravity (the cloth's forces; 40 particles,
// so the implicit steps solve densely) and an N-body system: the two force
// families of the study.
ParticleSystem spring_system(std::mt19937_64& rng, Index n) {
  ParticleSystem sys(testing::random_masses(rng, n));
  sys.add(std::make_shared<SpringNetwork>(testing::random_springs(rng, n, static_cast<int>(3 * n), 0.1), n));
  sys.add(std::make_shared<UniformGravity>(Vec3(0, 0, -9.81)));
  return sys;
}

ParticleSystem nbody_system(std::mt19937_64& rng, Index n) {
  ParticleSystem sys(testing::random_masses(rng, n));
  sys.add(std::make_shared<Gravitation>(1.0, 0.1));
  return sys;
}

class StepLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(StepLoop, AllocatesNothingOnASpringNetwork) {
  std::mt19937_64 rng(11);
  const ParticleSystem sys = spring_system(rng, 40);
  EXPECT_EQ(allocations_in_steps(sys, testing::random_state(rng, 40), GetParam(), 1e-3), 0);
}

// 300 particles: the implicit steps solve with BiCGSTAB on a sparse matrix
// (the step couples the velocities weakly). Past coupling 10
// they factor with Eigen's sparse LU, which allocates inside its
// factorisation: that path is not covered here.
TEST_P(StepLoop, AllocatesNothingOnALargeSparseSpringNetwork) {
  std::mt19937_64 rng(13);
  ParticleSystem sys(testing::random_masses(rng, 300));
  sys.add(std::make_shared<SpringNetwork>(testing::random_springs(rng, 300, 600, 0.1), 300));
  EXPECT_EQ(allocations_in_steps(sys, testing::random_state(rng, 300), GetParam(), 1e-3), 0);
}

TEST_P(StepLoop, AllocatesNothingOnAnNBodySystem) {
  std::mt19937_64 rng(12);
  const ParticleSystem sys = nbody_system(rng, 12);
  EXPECT_EQ(allocations_in_steps(sys, testing::random_state(rng, 12), GetParam(), 1e-3), 0);
}

INSTANTIATE_TEST_SUITE_P(Builtin, StepLoop,
                         ::testing::Values("explicit-euler", "symplectic-euler", "symplectic-euler-x",
                                           "velocity-verlet", "rk4", "forest-ruth", "implicit-euler",
                                           "implicit-midpoint", "implicit-euler-linear", "implicit-euler-linear-full",
                                           "xpbd"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(AllocationCounter, SeesOperatorNewAndEigensAllocations) {
  // The counter itself works: otherwise every test above passes vacuously.
  allocations = 0;
  armed = true;
  auto* volatile text = new std::string(100, 'x');  // the object and its buffer
  const Matrix3X m = Matrix3X::Zero(3, 1000);       // Eigen's aligned allocator
  armed = false;
  delete text;
  EXPECT_EQ(allocations, 3);
  EXPECT_EQ(m.cols(), 1000);
}

}  // namespace
}  // namespace odeval

#pragma once
// XPBD, extended position-based dynamics (Macklin, Mueller and Chentanez,
// 2016), with substeps (Macklin et al., Small Steps in Physics Simulation,
// 2019). Each step of h is `substeps` substeps of hs = h / substeps:
//
//   x_prev = x;  x* = x + hs v + hs^2 W f_ext(t_k, x, v)   (W = M^-1, 0 pinned)
//   x = x*, lambda = 0, then `iterations` Gauss-Seidel sweeps over the constraints
//   v = (x - x_prev) / hs  (summed as v + hs W f_ext + (x - x*) / hs).
//
// Every spring (forces whose append_springs() lists them: SpringNetwork,
// GridSprings) is a distance constraint C = |x_j - x_i| - l with compliance
// alpha = 1 / k; every other force (gravity, drag, gravitation, a drive) is
// external and seen at the start of the substep. A sweep visits the springs in
// the forces' order and each force's storage order, so runs are reproducible
// bit for bit. For one spring, with u = (x_j - x_i) / |x_j - x_i|,
// W_ij = w_i + w_j and the paper's
//   alpha~ = alpha / hs^2,  beta~ = hs^2 beta,  gamma = alpha~ beta~ / hs,
// the update (the paper's equation 26) is
//   dlambda = (-C - alpha~ lambda - gamma u . (e_j - e_i)) / ((1 + gamma) W_ij + alpha~)
//   lambda += dlambda;  x_i -= w_i u dlambda;  x_j += w_j u dlambda
// with e = x - x_prev. It is computed multiplied through by 1 / alpha~ =
// k hs^2, with a = k hs^2 and b = gamma / alpha~ = beta hs:
//   dlambda = (-a C - lambda - b u . (e_j - e_i)) / ((a + b) W_ij + 1),
// which stays finite for k = 0 (a pure damper) and keeps its terms O(1) for
// stiff springs.
//
// The damping coefficient. Rayleigh's dissipation D = beta/2 Cdot^2 gives the
// force -beta grad C^T Cdot; on i, with grad_i C = -u and Cdot = u . (v_j -
// v_i), that is beta (u . (v_j - v_i)) u, the damping term of springs.hpp's
// law with nu in place of beta. So beta = nu, gamma = nu / (k hs). At a
// converged solve each constraint row a C + lambda + b u . (e_j - e_i) = 0 gives
//   lambda = -hs^2 (k C(x) + nu u . (x - x_prev) / hs),
// and where the gradients do not turn during the solve (a linear constraint:
// a spring whose ends move along it) the position rows M (x - x*) = grad
// C(x)^T lambda, with v' = (x - x_prev) / hs, read
//   v' = v + hs W (f_ext(t_k, x_prev, v) + f_springs(x, v')),   x = x_prev + hs v':
// backward Euler for the springs (their elastic and damping terms at the new
// state) and forward for the external forces. One sweep solves one linear
// constraint exactly, so on the built-in `spring` problem (a pinned anchor
// and a mass moving along the spring) xpbd is backward Euler (implicit-
// euler). Otherwise each sweep moves x along the gradient where it is
// applied, M (x - x*) = sum over sweeps of grad C(x_sweep)^T dlambda, which
// is not grad C(x)^T lambda once the springs turn: the gradients turn by
// O(hs^2) in a solve, and the converged step differs from backward Euler by
// O(hs^4) in x and O(hs^3) in v (XPBD's assumption that the position rows'
// residual stays zero). Still a first-order method, O(h^2) from backward
// Euler over a run.
//
// Order 1 (also with velocity-dependent forces), not symplectic: the
// backward Euler part damps, by 1 / (1 + (hs w)^2) in energy a substep on an
// undamped mode of frequency w. Without springs a substep is x' = x + hs v +
// hs^2 a, v' = (x' - x) / hs = v + hs a: symplectic Euler (velocity first) to
// rounding. Lambda restarts at zero every substep and accumulates over the
// sweeps; without the accumulated lambda in the update the iteration would
// converge to the rigid constraint instead of the compliant one.
//
// Cost, counted as force evaluations: one a substep for the external forces
// (counted even without any) and one for each sweep (a sweep visits every
// spring once, as a spring force evaluation does), substeps (1 + iterations)
// a step.

#include <odeval/core/forces/springs.hpp>
#include <odeval/core/integrator.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace odeval {

template <class S>
class BasicXpbd final : public BasicIntegrator<S> {
 public:
  using typename BasicIntegrator<S>::ParticleSystem;
  using typename BasicIntegrator<S>::State;
  using typename BasicIntegrator<S>::Points;
  using typename BasicIntegrator<S>::ConstPoints;
  using Spring = BasicSpring<S>;
  using Force = BasicForce<S>;

  static constexpr std::string_view kName = "xpbd";
  // In the order of the constructor's arguments; "xpbd" alone takes the defaults.
  static constexpr std::array<IntegratorParameter, 2> kParameters{{
      {"substeps", 1, "substeps of h / substeps per step"},
      {"iterations", 10, "Gauss-Seidel sweeps over the springs per substep"},
  }};

  // Throws std::invalid_argument when either is below 1.
  explicit BasicXpbd(int substeps = kParameters[0].default_value, int iterations = kParameters[1].default_value)
      : substeps_(substeps), iterations_(iterations) {
    if (substeps < 1 || iterations < 1) {
      throw std::invalid_argument("xpbd: substeps and iterations must be integers >= 1, got substeps=" +
                                  std::to_string(substeps) + ", iterations=" + std::to_string(iterations));
    }
    if (substeps != kParameters[0].default_value || iterations != kParameters[1].default_value) {
      name_ += ":substeps=" + std::to_string(substeps) + ",iterations=" + std::to_string(iterations);
    }
  }
  // The values in kParameters' order (the catalog's parser).
  explicit BasicXpbd(std::span<const int, kParameters.size()> values) : BasicXpbd(values[0], values[1]) {}

  // The name is "xpbd" for the defaults and "xpbd:substeps=S,iterations=N"
  // (both keys, in that order) otherwise.
  [[nodiscard]] IntegratorTraits traits() const override { return {name_, 1, 1, false, true}; }

  [[nodiscard]] int substeps() const { return substeps_; }
  [[nodiscard]] int iterations() const { return iterations_; }

  void step(const ParticleSystem& system, State& s, S t, S h) override {
    split_forces(system);
    const Index n = s.size();
    f_.resize(3, n);
    x_prev_.resize(3, n);
    dx_.resize(3, n);
    lambda_.resize(springs_.size());
    const S hs = h / static_cast<S>(substeps_);
    for (int k = 0; k < substeps_; ++k) {
      predict(system, s, t + static_cast<S>(k) * hs, hs);
      std::fill(lambda_.begin(), lambda_.end(), S{0});
      for (int sweep = 0; sweep < iterations_; ++sweep) project(system.inverse_masses().data(), s, hs);
      update_velocities(system.inverse_masses().data(), s, hs);
    }
    this->count_force_evaluations(static_cast<std::uint64_t>(substeps_) *
                                  (1 + static_cast<std::uint64_t>(iterations_)));
  }

 private:
  // The springs (constraints) in the forces' order, and the other forces.
  // The vectors keep their capacity: after the first step no allocation.
  void split_forces(const ParticleSystem& system) {
    springs_.clear();
    external_.clear();
    for (const std::shared_ptr<const Force>& force : system.forces()) {
      if (!force->append_springs(springs_)) external_.push_back(force.get());
    }
  }

  // x_prev = x; x* = x + hs v + hs^2 w f_ext. A pinned particle stays.
  void predict(const ParticleSystem& system, State& s, S tk, S hs) {
    std::fill(f_.data(), f_.data() + f_.size(), S{0});
    std::fill(dx_.data(), dx_.data() + dx_.size(), S{0});
    if (!external_.empty()) {
      const BasicForceInput<S> in{tk, s.x(), s.v(), system.masses()};
      for (const Force* force : external_) force->accumulate(in, f_);
    }
    const Index n = s.size();
    S* __restrict x = s.data().data();
    const S* __restrict v = x + 3 * n;
    const S* __restrict f = f_.data();
    S* __restrict xp = x_prev_.data();
    const S* w = system.inverse_masses().data();
    for (Index i = 0; i < n; ++i) {
      const S c = hs * hs * w[i];
      for (Index d = 3 * i; d < 3 * i + 3; ++d) {
        xp[d] = x[d];
        if (w[i] != 0) x[d] += hs * v[d] + c * f[d];
      }
    }
  }

  // One Gauss-Seidel sweep over the springs, in order.
  void project(const S* w, State& s, S hs) {
    S* x = s.data().data();
    S* dx = dx_.data();
    const S* xp = x_prev_.data();
    for (std::size_t c = 0; c < springs_.size(); ++c) {
      const Spring& sp = springs_[c];
      const S wi = w[sp.i], wj = w[sp.j];
      if (wi + wj == 0) continue;  // both ends pinned: nothing can move
      S* xi = x + 3 * sp.i;
      S* xj = x + 3 * sp.j;
      const S* pi = xp + 3 * sp.i;
      const S* pj = xp + 3 * sp.j;
      const S d0 = xj[0] - xi[0], d1 = xj[1] - xi[1], d2 = xj[2] - xi[2];
      const S r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
      const S u0 = d0 / r, u1 = d1 / r, u2 = d2 / r;
      // u . (e_j - e_i): the elongation in this substep so far.
      const S stretch_rate = ((xj[0] - pj[0]) - (xi[0] - pi[0])) * u0 + ((xj[1] - pj[1]) - (xi[1] - pi[1])) * u1 +
                             ((xj[2] - pj[2]) - (xi[2] - pi[2])) * u2;
      const S a = sp.stiffness * hs * hs;  // 1 / alpha~
      const S b = sp.damping * hs;         // gamma / alpha~
      const S dl = (-a * (r - sp.rest_length) - lambda_[c] - b * stretch_rate) / ((a + b) * (wi + wj) + 1);
      lambda_[c] += dl;
      if (wi != 0) {  // a pinned end is never written
        const S gi = wi * dl;
        S* ci = dx + 3 * sp.i;
        xi[0] -= gi * u0, ci[0] -= gi * u0;
        xi[1] -= gi * u1, ci[1] -= gi * u1;
        xi[2] -= gi * u2, ci[2] -= gi * u2;
      }
      if (wj != 0) {
        const S gj = wj * dl;
        S* cj = dx + 3 * sp.j;
        xj[0] += gj * u0, cj[0] += gj * u0;
        xj[1] += gj * u1, cj[1] += gj * u1;
        xj[2] += gj * u2, cj[2] += gj * u2;
      }
    }
  }

  // v = (x - x_prev) / hs, as v + hs w f_ext + dx / hs with dx = x - x*
  // the sweeps' corrections summed apart: the same in exact arithmetic, but
  // x - x_prev would lose the digits of |x| / |hs v| to cancellation (on a
  // free damped pair, momentum drifted by 5e-12 of M V in 5000 steps). A
  // pinned particle's velocity is held at zero.
  void update_velocities(const S* w, State& s, S hs) {
    const Index n = s.size();
    S* __restrict v = s.data().data() + 3 * n;
    const S* __restrict f = f_.data();
    const S* __restrict dx = dx_.data();
    for (Index i = 0; i < n; ++i) {
      const S c = hs * w[i];
      for (Index d = 3 * i; d < 3 * i + 3; ++d) v[d] = w[i] != 0 ? v[d] + c * f[d] + dx[d] / hs : S{0};
    }
  }

  int substeps_;
  int iterations_;
  std::string name_{kName};
  std::vector<Spring> springs_;
  std::vector<const Force*> external_;
  typename Shapes<S>::Matrix3X f_;
  typename Shapes<S>::Matrix3X x_prev_;
  typename Shapes<S>::Matrix3X dx_;  // the sweeps' corrections, x - x*
  std::vector<S> lambda_;
};

using Xpbd = BasicXpbd<Real>;

}  // namespace odeval

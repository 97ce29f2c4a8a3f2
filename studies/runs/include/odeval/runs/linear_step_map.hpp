#pragma once
// The one-step map of an integrator on a problem's motion linearised about
// its initial state, and the map's spectral radius.
//
// Linearised about (x0, v0) at t0, the force is f0 + K dx + D dv with
// K = df/dx and D = df/dv there (the exact Jacobian, not the definite part
// the implicit steps may use). The deviations (dx, dv) then obey
// M dx'' = K dx + D dv, a linear system whose one-step map under an
// integrator whose step is linear in the state is a matrix: its columns are
// the steps of the basis vectors of the coordinates and velocities. Its
// eigenvalues decide the small motions' growth: they stay
// bounded while every |lambda| <= 1 (simple eigenvalues on the unit circle),
// and grow like rho^n over n steps otherwise.
//
// The coordinates are those the motion reaches: moving or accelerated at t0,
// or coupled by K or D to one that is. The rest stay exactly zero in a run
// (a spring stretched along its axis never moves sideways), so their modes
// (a damped spring's undamped transverse ones) do not decide its stability.
//
// The map exists for spring problems: every force a spring network, a grid
// of springs, uniform gravity or linear drag (their small motions are those
// of the linearisation). Up to kDenseMapParticleLimit free particles it is
// formed and its eigenvalues solved densely; above, only its largest growth
// is estimated, by power iteration (a dense eigen-solve of a cloth's map
// costs seconds, and the stability study needs one per dt it checks).
// Whether the integrator's step is linear in the state is checked (the map
// must carry a sum of two basis vectors to the sum of their images): an
// adaptive or nonlinear step has no such map and gets none.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/problems/problem.hpp>

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace odeval::runs {

// Free particles up to which the map is formed and solved densely: a
// 600 x 600 non-symmetric eigen-solve costs about 0.3 s, and the stability
// study solves hundreds of them per integrator.
inline constexpr Index kDenseMapParticleLimit = 20;

// Eigenvalues this close to 1 are rigid motions, not counted in the
// spectral radius (LinearStepMap::spectral_radius). A mode of frequency w
// has |lambda - 1| ~ h w, so only modes with h w below it are left out;
// explicit Euler's growth 1 + (h w)^2 / 2 on them is below 1e-12 a step.
inline constexpr Real kRigidEigenvalueDistance = 1e-6;

// Steps of the power iteration's estimate of the largest growth.
inline constexpr int kPowerIterations = 64;

// True when every force of `p` is one whose small motions its Jacobian
// describes (springs, uniform gravity, linear drag) and there is a spring.
[[nodiscard]] bool is_spring_problem(const Problem& p);

class LinearStepMap {
 public:
  // Empty when `p` is not a spring problem or the integrator's step at dt
  // `probe` is not linear in the state (or throws).
  [[nodiscard]] static std::optional<LinearStepMap> make(const Problem& p, const execution::IntegratorChoice& choice,
                                                         Real probe);

  // The 2F x 2F matrix of one step of size h (F coordinates reached):
  // coordinates first, then velocities.
  [[nodiscard]] Eigen::MatrixXd matrix(Real h);
  // max |lambda| of matrix(h) when dense() (rigid motions aside: see
  // kRigidEigenvalueDistance), else its power-iteration estimate
  // (growth_estimate); infinity when a step throws or is not finite.
  [[nodiscard]] Real spectral_radius(Real h);
  // The growth per step of a fixed start vector over the second half of
  // kPowerIterations steps: a lower estimate of the spectral radius, close
  // to it where one eigenvalue dominates.
  [[nodiscard]] Real growth_estimate(Real h);
  // Up to kDenseMapParticleLimit free particles.
  [[nodiscard]] bool dense() const { return dense_; }
  [[nodiscard]] Index dimension() const { return 2 * static_cast<Index>(dofs_.size()); }

 private:
  LinearStepMap() = default;
  // The step of the deviation `deviation` (2F: coordinates, then
  // velocities), as a 2F vector.
  [[nodiscard]] Eigen::VectorXd step(const Eigen::VectorXd& deviation, Real h);

  ParticleSystem linearised_;
  std::shared_ptr<Integrator> integrator_;  // shared: the map is copyable, its steps are sequential
  struct Dof {
    Index particle, axis;
  };
  std::vector<Dof> dofs_;  // the coordinates reached
  Real t0_ = 0;
  bool dense_ = true;
};

}  // namespace odeval::runs

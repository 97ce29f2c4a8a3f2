#pragma once
// What the implicit one-step methods share: Newton's method on the velocity
// change of a step.
//
// The methods here are implicit Runge-Kutta schemes of one stage on the
// first-order form (x, v)' = (v, a(x, v, t)). Eliminating the position
// makes each of them one nonlinear equation in dv, the velocity change of the
// step:
//     R(dv) = dv - h a(xs, vs, t + ct h) = 0,
//     xs = x0 + h (p0 v0 + p1 dv),   vs = v0 + q dv,
// with the Newton matrix dR/d(dv) = I - W (h q D + h^2 p1 K) (step_matrix.hpp).
//   backward Euler:    p0 = 1,   p1 = 1,   q = 1,   ct = 1
//   implicit midpoint: p0 = 1/2, p1 = 1/4, q = 1/2, ct = 1/2
// Newton starts from the linearised step (Baraff and Witkin's for backward
// Euler) and stops when its update is below `tolerance` times the velocity in
// the step (max |v0|, |v0 + dv|). It is the simplified Newton method of stiff
// ODE codes: the matrix is evaluated once, at the start of the step, and
// reused, since assembling it costs more than an iteration; its convergence
// is then linear with a rate of order h times the change of the Jacobian over
// the step. As in CVODE, the matrix then serves the next steps too (at most
// kMaxMatrixAge of them) while they are of the same system, h and method,
// the coupling is moderate (kReuseCouplingLimit) and the iteration keeps
// contracting undamped: such a step's predictor is Newton's first update
// from dv = 0 with the kept matrix, J^-1 h a(x0 + p0 h v0, v0) (the
// linearised step itself on a linear force and a fresh J), and it skips the
// assembly and factorisation (measured: about 45% less time for the
// implicit methods on the study's cloths, rope and chain).
// Updates are damped by the natural monotonicity test (Deuflhard,
// Newton Methods for Nonlinear Problems, 2004, section 3.3), and where the
// iteration contracts slowly or had to be damped the matrix is re-evaluated
// at every later iterate (full Newton), as it is past half the iteration cap.
// An update below the positions' rounding (8 ulp of max |x| / h) is converged
// whatever the tolerance. A step that does not converge within
// `max_iterations`, or meets a singular matrix, throws StepFailure with its
// time and the last update: never a silent result.

#include <odeval/core/integrator.hpp>
#include <odeval/core/integrators/step_matrix.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace odeval {

struct NewtonOptions {
  Real tolerance = 1e-12;  // relative to the velocity in the step
  int max_iterations = 50;
  // Build the predictor's (and the simplified iteration's) matrix from the
  // definite part of the force Jacobian (compressed springs' negative
  // transverse stiffness and the dampers' position derivative left out), as
  // cloth codes do; full Newton, when the iteration contracts slowly, takes
  // the exact Jacobian.
  bool definite_jacobian = true;
  // Keep the Newton matrix for later steps while it serves (see above);
  // false evaluates it at every step's start. Either way the residual is
  // exact: the results agree to the tolerance.
  bool reuse_matrix = true;
};

struct StageCoefficients {
  Real p0;  // weight of v0 in the stage position
  Real p1;  // weight of dv in the stage position
  Real q;   // weight of dv in the stage velocity
  Real ct;  // stage time, in steps
};

class NewtonVelocityStep : public Integrator {
 public:
  explicit NewtonVelocityStep(NewtonOptions options) : options_(options) {}

  [[nodiscard]] const NewtonOptions& options() const { return options_; }
  // Newton iterations of the last step.
  [[nodiscard]] int last_iterations() const { return iterations_; }
  // The most force evaluations one step makes: the predictor's, the
  // residual's at the start, and one per line-search trial of every
  // iteration.
  [[nodiscard]] static constexpr int max_evaluations_per_step(const NewtonOptions& options) {
    return 2 + options.max_iterations * (kMaxHalvings + 1);
  }

  // The next step evaluates its own Newton matrix.
  void reset() override { kept_.valid = false; }

  [[nodiscard]] LinearAlgebraWork linear_algebra() const override {
    LinearAlgebraWork w = matrix_.work();
    w.jacobian_evaluations = jacobian_evaluations();
    w.force_evaluation_seconds = force_timer_.typical();
    return w;
  }

 protected:
  // The linearised step (Baraff and Witkin's, for backward Euler): a
  // expanded about (x0, v0, t) turns R(dv) = 0 into
  //     J dv = h a0 + h^2 p0 W K v0,   J = I - W (h q D + h^2 p1 K) at (x0, v0).
  // Leaves dv in dv() and J factored for the iterations. Throws StepFailure
  // on a singular J. `accuracy` bounds the solve's error in dv (0: to
  // rounding, where the linearised step is the method itself).
  void predict_velocity_change(const ParticleSystem& system, const State& s, Real t, Real h, const StageCoefficients& c,
                               Real accuracy = 0) {
    matrix_.use_definite_part(options_.definite_jacobian);
    const Index n = s.size();
    stage_.resize(n);
    stage_.x() = s.x();
    stage_.v() = s.v();
    a_.resize(3, n);
    rhs_.resize(3, n);
    dv_.resize(3, n);
    timed_accelerations(system, t, s.x(), s.v(), a_);
    v0_ = s.v();
    count_jacobian();
    matrix_.assemble(
        system, c.q * h, c.p1 * h * h, [&](JacobianSink& sink) { system.add_jacobian(t, stage_, sink); }, &v0_, &rhs_);
    rhs_ = h * a_ + (c.p0 * h * h) * rhs_;
    if (!matrix_.solve(rhs_, dv_, accuracy)) fail(t, h, matrix_.why());
  }

  // Solves R(dv) = 0 for the step from (x0, v0) at t; leaves dv in dv().
  // Starts from the linearised step, whose matrix the simplified Newton
  // iteration then reuses: far better than dv = 0 where the step is large
  // against the stiff modes (a cloth at its frame time).
  void solve_velocity_change(const ParticleSystem& system, const State& s, Real t, Real h, const StageCoefficients& c) {
    const Index n = s.size();
    const Real v_scale = s.v().cwiseAbs().maxCoeff();
    const bool reuse = options_.reuse_matrix && kept_.valid && kept_.system == &system && kept_.particles == n &&
                       kept_.h == h && kept_.c.p0 == c.p0 && kept_.c.p1 == c.p1 && kept_.c.q == c.q &&
                       kept_.age < kMaxMatrixAge;
    kept_.valid = false;
    residual_.resize(3, n);
    trial_.resize(3, n);
    trial_residual_.resize(3, n);
    update_.resize(3, n);
    next_update_.resize(3, n);
    const Real ts = t + c.ct * h;
    const auto residual_at = [&](const Matrix3X& dv, Matrix3X& r) {
      stage_.x() = s.x() + h * (c.p0 * s.v() + c.p1 * dv);
      stage_.v() = s.v() + c.q * dv;
      timed_accelerations(system, ts, stage_.x(), stage_.v(), a_);
      r = dv - h * a_;
      return r.cwiseAbs().maxCoeff();
    };
    // The predictor is only Newton's starting point: solved to the accuracy
    // asked of an update, since Newton corrects the rest (solving it to
    // rounding took half of BiCGSTAB's iterations on the 16 x 16 cloth).
    const Real predictor_accuracy = Real{0.1} * options_.tolerance * v_scale;
    if (reuse) {
      // With the kept matrix J: dv = J^-1 h a(x0 + p0 h v0, v0), Newton's
      // first update from dv = 0, taken whole as the linearised step is (it
      // is that step on a linear force, up to the matrix's age).
      // (The work arrays have this size since the matrix's own step.)
      ++kept_.age;
      dv_.setZero();
      (void)residual_at(dv_, residual_);
      if (!matrix_.solve(residual_, dv_, predictor_accuracy)) fail(t, h, matrix_.why());
      dv_ = -dv_;
    } else {
      predict_velocity_change(system, s, t, h, c, predictor_accuracy);
      kept_ = {&system, n, h, c, 0, false};
    }
    Real norm = residual_at(dv_, residual_);
    bool full_newton = false;
    Real previous_size = 0;
    Real last = 0;
    // The rounding floor of the update: the forces are evaluated at positions
    // known to an ulp, which moves h a by about h w^2 ulp(x), and the solve
    // divides that by J ~ 1 + (h w)^2. With the coupling c ~ (h w)^2 of J,
    // that is at most 8 ulp(max |x|) / h x min(1, c). Reached when the motion
    // has been damped far below its start (a long backward Euler run): the
    // tolerance relative to the velocity alone would then ask for more than
    // the arithmetic gives. Zero without coupling (free fall). |h|: a step
    // back in time (h < 0) has the same floor.
    const Real floor = 8 * std::numeric_limits<Real>::epsilon() * s.x().cwiseAbs().maxCoeff() / std::abs(h) *
                       std::min(Real{1}, matrix_.coupling());
    bool have_update = false;  // update_ already holds J^-1 R at dv (from the line search)
    bool matrix_changed = false;
    for (iterations_ = 1; iterations_ <= options_.max_iterations; ++iterations_) {
      if (full_newton || 2 * iterations_ > options_.max_iterations) {
        // The stage of the current iterate: residual_at left it there.
        // Full Newton takes the exact Jacobian: near the solution it
        // contracts quadratically where the definite part (a different
        // matrix) may not contract at all.
        matrix_.use_definite_part(false);
        jacobian(system, ts, c.q * h, c.p1 * h * h);
        matrix_changed = true;
        have_update = false;
      }
      const Real resolved = options_.tolerance * std::max(v_scale, (s.v() + dv_).cwiseAbs().maxCoeff()) + floor;
      // A tenth of the accuracy asked of the update is enough for the solve.
      if (!have_update && !matrix_.solve(residual_, update_, Real{0.1} * resolved)) fail(t, h, matrix_.why());
      have_update = false;
      if (!update_.allFinite()) fail(t, h, "the Newton update is not finite");
      const Real size = update_.cwiseAbs().maxCoeff();
      if (size <= resolved) {
        dv_ -= update_;
        // The matrix is still the one evaluated at a step's start: the next
        // step of the same system and h may iterate with it.
        kept_.valid = !full_newton && !matrix_changed && matrix_.coupling() <= kReuseCouplingLimit;
        return;
      }
      // Damping by Deuflhard's natural monotonicity test: far from the
      // solution (h w = 250 on a buckling cloth) the full update overshoots,
      // so take dv - alpha u with the largest alpha = 2^-k for which the
      // next simplified update, J^-1 R(dv - alpha u) with the same J, is
      // shorter than u by the factor (1 - alpha / 4). The residual's own
      // norm is no judge here: dominated by the stiffest springs, it can grow
      // along a step that brings every velocity closer to the solution, and
      // halving until it falls stalls the iteration at alpha ~ 1/64.
      Real alpha = 1;
      Real trial_norm = 0;
      const Real length = update_.norm();
      for (int halving = 0;; ++halving) {
        trial_ = dv_ - alpha * update_;
        trial_norm = residual_at(trial_, trial_residual_);
        // Within a thousand times the resolution an update cannot overshoot.
        if (size <= 1000 * resolved || halving == kMaxHalvings) break;
        if (!matrix_.solve(trial_residual_, next_update_, Real{0.1} * resolved)) fail(t, h, matrix_.why());
        if (next_update_.norm() <= (1 - alpha / 4) * length) {
          have_update = true;
          break;
        }
        alpha /= 2;
      }
      // The simplified matrix is not good enough here when the update had to
      // be cut, or when the iteration contracts slowly (CVODE's test on the
      // convergence rate): evaluate the matrix at every iterate from now on.
      if (alpha < 1 || (previous_size > 0 && size > Real{0.3} * previous_size)) full_newton = true;
      previous_size = size;
      dv_.swap(trial_);
      residual_.swap(trial_residual_);
      // The test's simplified update is the next iteration's update, unless
      // the matrix is evaluated again there.
      if (have_update) update_.swap(next_update_);
      norm = trial_norm;
      if (!std::isfinite(norm)) fail(t, h, "the Newton iterate is not finite");
      last = alpha * size / resolved * options_.tolerance;  // in units of the velocity, as the tolerance
    }
    --iterations_;
    std::ostringstream why;
    why << "Newton did not converge in " << options_.max_iterations << " iterations (last update " << last
        << " of the velocity, tolerance " << options_.tolerance << ", residual " << norm << ")";
    fail(t, h, why.str());
  }

  // Assembles the Newton matrix I - W (cv D + cx K) at the current stage.
  void jacobian(const ParticleSystem& system, Real t, Real cv, Real cx) {
    count_jacobian();
    matrix_.assemble(system, cv, cx, [&](JacobianSink& sink) { system.add_jacobian(t, stage_, sink); });
  }

  [[noreturn]] void fail(Real t, Real h, const std::string& why) const {
    std::ostringstream text;
    text << traits().name << ": step from t = " << t << " (h = " << h << ") failed: " << why;
    throw StepFailure(text.str(), t);
  }

  Matrix3X& dv() { return dv_; }

 private:
  // The force evaluations, timed: the unit the linear algebra's cost is
  // measured in (LinearAlgebraWork).
  void timed_accelerations(const ParticleSystem& system, Real t, ConstPoints x, ConstPoints v, Points a) {
    force_timer_.run([&] { accelerations(system, t, x, v, a); });
  }
  SampledTimer force_timer_;
  NewtonOptions options_;
  int iterations_ = 0;
  // What the Newton matrix in matrix_ was evaluated for.
  struct KeptMatrix {
    const ParticleSystem* system = nullptr;
    Index particles = 0;
    Real h = 0;
    StageCoefficients c{};
    int age = 0;         // steps it has served since its evaluation
    bool valid = false;  // false: evaluate afresh at the next step
  };
  KeptMatrix kept_;
  static constexpr int kMaxMatrixAge = 20;
  // The largest coupling (about (h w)^2, StepMatrix::coupling) at which a
  // matrix is kept. Beyond it the step equation is far from linear over a
  // step and a kept matrix's predictor may lead Newton to another of its
  // roots: implicit midpoint on `spring` at h w = 45 took, at the fourth
  // step, a solution with 6 times the velocity amplitude. Below it the kept
  // and fresh predictors differ little; the limit costs 4% of the gain.
  static constexpr Real kReuseCouplingLimit = 10;
  State stage_;
  Matrix3X dv_;
  Matrix3X a_;
  Matrix3X rhs_;
  Matrix3X v0_;
  Matrix3X residual_;
  Matrix3X trial_;
  Matrix3X trial_residual_;
  Matrix3X update_;
  Matrix3X next_update_;
  static constexpr int kMaxHalvings = 12;
  StepMatrix matrix_;
};

}  // namespace odeval

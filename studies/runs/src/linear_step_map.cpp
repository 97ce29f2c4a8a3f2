#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/runs/linear_step_map.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <vector>

namespace odeval::runs {

using execution::IntegratorChoice;

namespace {

// f = K x + D v from the Jacobian's 3 x 3 blocks, as received: the force of
// the linearised deviations (the constant f0 left out, so that the step of
// a deviation is linear, not affine).
class LinearisedForce final : public Force {
 public:
  struct Block {
    Index row, col;
    Mat3 m;
  };
  std::vector<Block> position, velocity;

  [[nodiscard]] std::string describe() const override { return "linearised force"; }
  void accumulate(const ForceInput& in, Points f) const override {
    for (const auto& b : position) f.col(b.row) += b.m * in.x.col(b.col);
    for (const auto& b : velocity) f.col(b.row) += b.m * in.v.col(b.col);
  }
  [[nodiscard]] Real potential_energy(const ForceInput& /*in*/) const override { return 0; }
  [[nodiscard]] bool velocity_dependent() const override { return !velocity.empty(); }
  void add_jacobian(const ForceInput& /*in*/, JacobianSink& sink) const override {
    for (const auto& b : position) sink.add_position_block(b.row, b.col, b.m);
    for (const auto& b : velocity) sink.add_velocity_block(b.row, b.col, b.m);
  }
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override {
    return static_cast<Index>(position.size() + velocity.size());
  }
};

// Collects the exact Jacobian (definite_part() is false).
class BlockCollector final : public JacobianSink {
 public:
  explicit BlockCollector(LinearisedForce& f) : f_(f) {}
  void add_position_block(Index row, Index col, const Mat3& dfdx) override {
    if (!dfdx.isZero(0)) f_.position.push_back({row, col, dfdx});
  }
  void add_velocity_block(Index row, Index col, const Mat3& dfdv) override {
    if (!dfdv.isZero(0)) f_.velocity.push_back({row, col, dfdv});
  }

 private:
  LinearisedForce& f_;
};

template <class F>
bool is_a(const Force& f) {
  return dynamic_cast<const F*>(&f) != nullptr;
}

}  // namespace

bool is_spring_problem(const Problem& p) {
  bool springs = false;
  for (const auto& f : p.system.forces()) {
    const bool spring = is_a<SpringNetwork>(*f) || is_a<GridSprings>(*f);
    if (!spring && !is_a<UniformGravity>(*f) && !is_a<LinearDrag>(*f)) return false;
    springs = springs || spring;
  }
  return springs;
}

std::optional<LinearStepMap> LinearStepMap::make(const Problem& p, const IntegratorChoice& choice, Real probe) {
  if (!is_spring_problem(p)) return std::nullopt;
  // The linearised force is no spring network: a step that projects the
  // springs as constraints would see only its external forces in it.
  if (choice.make()->traits().projects_springs) return std::nullopt;
  const ParticleSystem& system = p.system;
  const Index n = system.size();
  std::vector<bool> pinned;
  Index free = 0;
  for (Index i = 0; i < n; ++i) {
    pinned.push_back(system.pinned(i));
    free += system.pinned(i) ? 0 : 1;
  }
  if (free == 0) return std::nullopt;
  auto force = std::make_shared<LinearisedForce>();
  BlockCollector sink(*force);
  system.add_jacobian(p.t0, p.initial, sink);

  // The coordinates the motion reaches: those moving or accelerated at t0,
  // and every coordinate the linearised force couples to one of them. The
  // others stay exactly zero in a run (a spring on its axis never moves
  // sideways), so their modes (the undamped transverse ones of a damped
  // spring, which explicit Euler would grow) do not decide its stability.
  Matrix3X a(3, n);
  system.accelerations(p.t0, p.initial.x(), p.initial.v(), a);
  std::vector<bool> reached(static_cast<std::size_t>(3 * n), false);
  auto dof = [](Index particle, Index axis) { return static_cast<std::size_t>(3 * particle + axis); };
  for (Index i = 0; i < n; ++i) {
    for (Index k = 0; k < 3; ++k) {
      reached[dof(i, k)] = !system.pinned(i) && (p.initial.v()(k, i) != 0 || a(k, i) != 0);
    }
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto* blocks : {&force->position, &force->velocity}) {
      for (const auto& b : *blocks) {
        if (system.pinned(b.row)) continue;
        for (Index r = 0; r < 3; ++r) {
          for (Index c = 0; c < 3; ++c) {
            if (b.m(r, c) != 0 && reached[dof(b.col, c)] && !reached[dof(b.row, r)]) {
              reached[dof(b.row, r)] = true;
              grew = true;
            }
          }
        }
      }
    }
  }
  LinearStepMap m;
  for (Index i = 0; i < n; ++i) {
    for (Index k = 0; k < 3; ++k) {
      if (reached[dof(i, k)]) m.dofs_.push_back({i, k});
    }
  }
  // A system at rest in equilibrium: every small motion is possible.
  if (m.dofs_.empty()) {
    for (Index i = 0; i < n; ++i) {
      for (Index k = 0; k < 3; ++k) {
        if (!system.pinned(i)) m.dofs_.push_back({i, k});
      }
    }
  }
  m.linearised_ = ParticleSystem(system.masses(), pinned);
  m.linearised_.add(force);
  m.integrator_ = choice.make();
  m.t0_ = p.t0;
  m.dense_ = free <= kDenseMapParticleLimit;
  // Linear in the state: the step of e_0 + e_last is the sum of theirs (to
  // rounding), checked where the map will be used.
  const Index d = m.dimension();
  try {
    Eigen::VectorXd e0 = Eigen::VectorXd::Zero(d), e1 = Eigen::VectorXd::Zero(d);
    e0[0] = 1;
    e1[d - 1] = 1;
    const Eigen::VectorXd s0 = m.step(e0, probe), s1 = m.step(e1, probe), s01 = m.step(e0 + e1, probe);
    const Real scale = s0.norm() + s1.norm();
    if (!s01.allFinite() || !(scale > 0) || (s01 - s0 - s1).norm() > 1e-9 * scale) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return m;
}

Eigen::VectorXd LinearStepMap::step(const Eigen::VectorXd& deviation, Real h) {
  const Index f = static_cast<Index>(dofs_.size());
  State s(linearised_.size());
  for (Index k = 0; k < f; ++k) {
    const auto [particle, axis] = dofs_[static_cast<std::size_t>(k)];
    s.x()(axis, particle) = deviation[k];
    s.v()(axis, particle) = deviation[f + k];
  }
  integrator_->reset();
  integrator_->step(linearised_, s, t0_, h);
  Eigen::VectorXd out(2 * f);
  for (Index k = 0; k < f; ++k) {
    const auto [particle, axis] = dofs_[static_cast<std::size_t>(k)];
    out[k] = s.x()(axis, particle);
    out[f + k] = s.v()(axis, particle);
  }
  return out;
}

Eigen::MatrixXd LinearStepMap::matrix(Real h) {
  const Index n = dimension();
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
  for (Index j = 0; j < n; ++j) {
    e[j] = 1;
    m.col(j) = step(e, h);
    e[j] = 0;
  }
  return m;
}

Real LinearStepMap::growth_estimate(Real h) {
  const Index n = dimension();
  // A fixed start with a part along every direction (deterministic).
  Eigen::VectorXd y(n);
  for (Index i = 0; i < n; ++i) y[i] = 1 + 0.5 * std::sin(static_cast<Real>(i) + 1);
  y.normalize();
  Real log_growth = 0;
  try {
    for (int k = 0; k < kPowerIterations; ++k) {
      y = step(y, h);
      const Real norm = y.norm();
      if (!std::isfinite(norm)) return std::numeric_limits<Real>::infinity();
      if (!(norm > 0)) return 0;
      if (2 * k >= kPowerIterations) log_growth += std::log(norm);
      y /= norm;
    }
  } catch (const std::exception&) {
    return std::numeric_limits<Real>::infinity();
  }
  return std::exp(log_growth / (kPowerIterations - kPowerIterations / 2));
}

Real LinearStepMap::spectral_radius(Real h) {
  if (!dense_) return growth_estimate(h);
  Eigen::MatrixXd m;
  try {
    m = matrix(h);
  } catch (const std::exception&) {
    return std::numeric_limits<Real>::infinity();
  }
  if (!m.allFinite()) return std::numeric_limits<Real>::infinity();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
  if (solver.info() != Eigen::Success) return std::numeric_limits<Real>::infinity();
  // Eigenvalues within kRigidEigenvalueDistance of 1 are rigid motions (a
  // free pair's translation and rotation): a Jordan block at 1, whose
  // motion grows linearly in t, and whose computed eigenvalues scatter by
  // sqrt(rounding) ~ 1e-8 about 1, some above it. They are not counted.
  Real rho = 0;
  for (const auto& lambda : solver.eigenvalues()) {
    if (std::abs(lambda - 1.0) > kRigidEigenvalueDistance) rho = std::max(rho, std::abs(lambda));
  }
  return rho;
}

}  // namespace odeval::runs

// The extended-precision reference, rkf78-long-double: the problem's own
// forces (the core's, through scalar_cast) evaluated and integrated in long
// double, by Boost.Odeint's runge_kutta_fehlberg78 under its step-size
// controller, a step landing exactly on every output time.
//
// Why this method: an explicit embedded pair of order 8 (error estimate of
// order 7) takes few steps at tolerances near long double's epsilon
// (1.1e-19) on the non-stiff problems it is meant for, works on any scalar
// type, and needs no Jacobian; stepping onto the output times avoids the
// interpolation error of a dense output. Why long double: x87 arithmetic
// runs at hardware speed, and its 64-bit mantissa puts the reference's
// rounding 2048 times below double's, far under every error it judges. The
// driver loop is this file's own, not odeint's integrate_times, which sums
// the time plainly (see CompensatedTime). The reference's own error is
// measured by the studies (self-convergence at tau and tau / 1000), never
// assumed from the tolerance.
//
// Step control as GSL's: the local error of component i stays below
// atol * scale_i + rtol * |y_i|, scale_i = L for positions and V for
// velocities. Odeint's checker takes one atol, so the solver integrates the
// scaled variables y = (x / L, v / V), y' = (v / L, a / V).

#include <odeval/core/scalar_cast.hpp>
#include <odeval/reference/reference.hpp>

#include "common.hpp"
#include "defaults.hpp"
#include "factories.hpp"

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <boost/version.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace odeval {

namespace {

namespace odeint = boost::numeric::odeint;

using Extended = long double;
using Vector = std::vector<Extended>;

constexpr const char* kName = "rkf78-long-double";

// y' in the scaled variables; counts evaluations and answers a stop request.
class ScaledRhs {
 public:
  ScaledRhs(const BasicParticleSystem<Extended>& system, const ReferenceOptions& options, long& evaluations)
      : system_(system),
        length_(options.length_scale),
        velocity_(options.velocity_scale),
        stop_(options.stop),
        evaluations_(evaluations),
        state_(system.size()),
        a_(3, system.size()) {}

  void operator()(const Vector& y, Vector& dydt, Extended t) {
    if (stop_.stop_requested()) throw Interrupted();
    ++evaluations_;
    const Index m = 3 * state_.size();
    for (Index k = 0; k < m; ++k) {
      state_.data()[k] = length_ * y[static_cast<std::size_t>(k)];
      state_.data()[m + k] = velocity_ * y[static_cast<std::size_t>(m + k)];
    }
    system_.accelerations(t, state_.x(), state_.v(), a_);
    for (Index k = 0; k < m; ++k) {
      dydt[static_cast<std::size_t>(k)] = state_.data()[m + k] / length_;
      dydt[static_cast<std::size_t>(m + k)] = a_.data()[k] / velocity_;
    }
  }

 private:
  const BasicParticleSystem<Extended>& system_;
  Extended length_;
  Extended velocity_;
  std::stop_token stop_;
  long& evaluations_;
  BasicState<Extended> state_;
  Shapes<Extended>::Matrix3X a_;
};

// t0 + the sum of the steps, summed with compensation (Fast2Sum). Summed
// plainly, the time rounds by eps t at every one of thousands of adaptive
// steps: on the Kepler orbit e = 0.6 over 10 periods at 1e-18 that left an
// error of 1.4e-15 of L, against 3e-16 compensated (measured). Where the
// sum reaches an output time, it is set to it.
class CompensatedTime {
 public:
  explicit CompensatedTime(Real t0) : hi_(t0) {}
  [[nodiscard]] Extended value() const { return hi_; }
  // target - t, to the compensated sum's accuracy; a remainder below
  // 8 ulp of the target counts as arrived.
  [[nodiscard]] Extended until(Real target) const {
    const Extended left = (Extended(target) - hi_) - lo_;
    return left > 8 * std::numeric_limits<Extended>::epsilon() * std::abs(Extended(target)) ? left : 0;
  }
  void add(Extended step) {
    const Extended sum = hi_ + step;
    lo_ += std::abs(hi_) >= std::abs(step) ? (hi_ - sum) + step : (step - sum) + hi_;
    hi_ = sum + lo_;
    lo_ -= hi_ - sum;
  }
  void land(Real target) {
    hi_ = target;
    lo_ = 0;
  }

 private:
  Extended hi_;
  Extended lo_ = 0;
};

using Stepper = odeint::runge_kutta_fehlberg78<Vector, Extended>;
using Checker = odeint::default_error_checker<Extended, odeint::range_algebra, odeint::default_operations>;
using Controlled = odeint::controlled_runge_kutta<Stepper, Checker>;

// Rejected tries of one step before the solve is a failure (odeint's own
// integrate functions allow 500).
constexpr int kMaxRejections = 500;

class OdeintReference final : public Reference {
 public:
  OdeintReference(Real rtol, Real atol, long max_steps, ReferenceOptions options)
      : rtol_(rtol), atol_(atol), max_steps_(max_steps), options_(std::move(options)) {}

  [[nodiscard]] std::string name() const override { return kName; }

  [[nodiscard]] ReferenceSolution solve(const ParticleSystem& system, const State& initial, Real t0,
                                        std::span<const Real> times) const override {
    detail::check_initial_state(system, initial);
    detail::check_output_times(t0, times);
    if (system.size() == 0) throw std::invalid_argument(name() + ": the system has no particles");
    const BasicParticleSystem<Extended> extended = scalar_cast<Extended>(system);

    ReferenceSolution out;
    out.relative_tolerance = rtol_;
    out.absolute_tolerance = atol_;
    out.settings = describe();
    out.times.assign(times.begin(), times.end());
    out.states.reserve(times.size());

    Vector y = scaled(initial);
    long evaluations = 0;
    ScaledRhs rhs(extended, options_, evaluations);
    // a_x = 1, a_dxdt = 0: the tolerance is on |y|, as GSL's a_y = 1, a_dydt = 0.
    Controlled stepper(Checker(atol_, rtol_, 1, 0));
    const Real span = times.empty() ? Real{0} : times.back() - t0;
    Extended proposal = span > 0 ? Extended(1e-6) * span : Extended(1e-6);
    CompensatedTime t(t0);
    long steps = 0;
    for (const Real target : times) {
      long steps_here = 0;
      for (Extended left = t.until(target); left > 0; left = t.until(target)) {
        if (++steps_here > max_steps_) {
          throw ReferenceFailure(
              kName, "max_steps", static_cast<Real>(t.value()),
              "more than " + std::to_string(max_steps_) + " steps before the output time " + number_text(target));
        }
        const bool cut = proposal >= left;  // this step would land on the output time
        Extended step = cut ? left : proposal;
        Extended next = step;
        for (int failures = 0;; ++failures) {
          Extended t_stage = t.value();
          next = step;
          if (stepper.try_step(std::ref(rhs), y, t_stage, next) == odeint::success) break;
          step = next;  // rejected: try_step shortened it
          if (failures == kMaxRejections || t.value() + step == t.value()) {
            throw ReferenceFailure(kName, "step_adjustment", static_cast<Real>(t.value()),
                                   "no step size meets the tolerance (" + std::to_string(failures + 1) +
                                       " rejected tries, the last of " + number_text(static_cast<Real>(step)) + ")");
          }
        }
        ++steps;
        if (cut && step == left) {
          t.land(target);  // a cut step says nothing about the next one: keep the proposal
        } else {
          t.add(step);
          proposal = next;
        }
      }
      out.states.push_back(unscaled(y, system.size()));
    }
    out.statistics.steps = static_cast<long>(steps);
    out.statistics.rhs_evaluations = evaluations;
    return out;
  }

 private:
  // (x / L, v / V): every double is a long double exactly; the scaling
  // rounds once, at long double's precision.
  [[nodiscard]] Vector scaled(const State& s) const {
    const Index m = 3 * s.size();
    Vector y(static_cast<std::size_t>(2 * m));
    for (Index k = 0; k < m; ++k) {
      y[static_cast<std::size_t>(k)] = Extended(s.data()[k]) / Extended(options_.length_scale);
      y[static_cast<std::size_t>(m + k)] = Extended(s.data()[m + k]) / Extended(options_.velocity_scale);
    }
    return y;
  }
  // The state in double, rounded to nearest.
  [[nodiscard]] State unscaled(const Vector& y, Index particles) const {
    State s(particles);
    const Index m = 3 * particles;
    for (Index k = 0; k < m; ++k) {
      s.data()[k] = static_cast<Real>(Extended(options_.length_scale) * y[static_cast<std::size_t>(k)]);
      s.data()[m + k] = static_cast<Real>(Extended(options_.velocity_scale) * y[static_cast<std::size_t>(m + k)]);
    }
    return s;
  }

  [[nodiscard]] std::string describe() const {
    return "Boost.Odeint " + std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) +
           " runge_kutta_fehlberg78, controlled, exact output times, in long double (" +
           std::to_string(std::numeric_limits<Extended>::digits) + "-bit mantissa)" +
           detail::tolerance_text(rtol_, atol_, options_, max_steps_);
  }

  Real rtol_;
  Real atol_;
  long max_steps_;
  ReferenceOptions options_;
};

}  // namespace

namespace detail {

std::unique_ptr<Reference> make_rkf78_long_double(const ReferenceOptions& options) {
  check_common_options(options, kName);
  const Real rtol = options.relative_tolerance > 0 ? options.relative_tolerance : defaults::kExtendedTolerance;
  const Real atol = options.absolute_tolerance > 0 ? options.absolute_tolerance : defaults::kExtendedTolerance;
  const long max_steps = options.max_steps > 0 ? options.max_steps : defaults::kMaxStepsPerOutput;
  return std::make_unique<OdeintReference>(rtol, atol, max_steps, options);
}

}  // namespace detail

}  // namespace odeval

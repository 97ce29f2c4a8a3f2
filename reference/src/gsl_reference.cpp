// GSL odeiv2 references through gsl_odeiv2_driver:
//   gsl-rk8pd: explicit Runge-Kutta Prince-Dormand 8(9) (the default GSL reference);
//   gsl-rkf45: explicit Runge-Kutta-Fehlberg 4(5);
//   gsl-msbdf: variable-order (1-5) multistep BDF, with the analytic dense
//              Jacobian of the first-order system (dfdt = 0: every core force
//              is autonomous, ForceInput::t is not read by any of them).
// Step control: gsl_odeiv2_driver_alloc_scaled_new with a_y = 1, a_dydt = 0
// and scale_abs = (L, ..., V, ...), i.e. the local error of component i is
// kept below atol * scale_i + rtol * |y_i|.
//
// GSL's error handler is process-global and aborts by default. The library
// turns it off (gsl_set_error_handler_off) once, under std::call_once, when the
// first GSL reference is created, and checks every status instead; that is
// its only global side effect.

#include <odeval/reference/reference.hpp>

#include <odeval/core/sampled_timer.hpp>

#include "common.hpp"
#include "defaults.hpp"
#include "factories.hpp"
#include "jacobian.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_version.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>

static_assert(std::is_same_v<double, odeval::Real>, "GSL odeiv2 works in double");

namespace odeval {

namespace {

enum class Stepper { rk8pd, rkf45, msbdf };

struct GslSettings {
  Stepper stepper = Stepper::rk8pd;
  Real rtol = 0;
  Real atol = 0;
  long max_steps = 0;
  ReferenceOptions options;
};

const char* stepper_name(Stepper s) {
  switch (s) {
    case Stepper::rk8pd:
      return "gsl-rk8pd";
    case Stepper::rkf45:
      return "gsl-rkf45";
    case Stepper::msbdf:
      return "gsl-msbdf";
  }
  return "gsl";
}

const gsl_odeiv2_step_type* stepper_type(Stepper s) {
  switch (s) {
    case Stepper::rk8pd:
      return gsl_odeiv2_step_rk8pd;
    case Stepper::rkf45:
      return gsl_odeiv2_step_rkf45;
    case Stepper::msbdf:
      return gsl_odeiv2_step_msbdf;
  }
  return gsl_odeiv2_step_rk8pd;
}

// The symbolic name of a GSL status code (gsl_errno.h).
std::string gsl_status_name(int status) {
  switch (status) {
    // clang-format off
    case GSL_SUCCESS: return "GSL_SUCCESS";
    case GSL_FAILURE: return "GSL_FAILURE";
    case GSL_CONTINUE: return "GSL_CONTINUE";
    case GSL_EDOM: return "GSL_EDOM";
    case GSL_ERANGE: return "GSL_ERANGE";
    case GSL_EFAULT: return "GSL_EFAULT";
    case GSL_EINVAL: return "GSL_EINVAL";
    case GSL_EFAILED: return "GSL_EFAILED";
    case GSL_EFACTOR: return "GSL_EFACTOR";
    case GSL_ESANITY: return "GSL_ESANITY";
    case GSL_ENOMEM: return "GSL_ENOMEM";
    case GSL_EBADFUNC: return "GSL_EBADFUNC";
    case GSL_ERUNAWAY: return "GSL_ERUNAWAY";
    case GSL_EMAXITER: return "GSL_EMAXITER";
    case GSL_EZERODIV: return "GSL_EZERODIV";
    case GSL_EBADTOL: return "GSL_EBADTOL";
    case GSL_ETOL: return "GSL_ETOL";
    case GSL_EUNDRFLW: return "GSL_EUNDRFLW";
    case GSL_EOVRFLW: return "GSL_EOVRFLW";
    case GSL_ELOSS: return "GSL_ELOSS";
    case GSL_EROUND: return "GSL_EROUND";
    case GSL_EBADLEN: return "GSL_EBADLEN";
    case GSL_ENOTSQR: return "GSL_ENOTSQR";
    case GSL_ESING: return "GSL_ESING";
    case GSL_EDIVERGE: return "GSL_EDIVERGE";
    case GSL_EUNSUP: return "GSL_EUNSUP";
    case GSL_EUNIMPL: return "GSL_EUNIMPL";
    case GSL_ECACHE: return "GSL_ECACHE";
    case GSL_ETABLE: return "GSL_ETABLE";
    case GSL_ENOPROG: return "GSL_ENOPROG";
    case GSL_ENOPROGJ: return "GSL_ENOPROGJ";
    case GSL_ETOLF: return "GSL_ETOLF";
    case GSL_ETOLX: return "GSL_ETOLX";
    case GSL_ETOLG: return "GSL_ETOLG";
    case GSL_EOF: return "GSL_EOF";
      // clang-format on
  }
  return "GSL status " + std::to_string(status);
}

void turn_gsl_error_handler_off() {
  static std::once_flag once;  // the library's only global: set once, never reset
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

struct DriverDeleter {
  void operator()(gsl_odeiv2_driver* d) const noexcept { gsl_odeiv2_driver_free(d); }
};

// One GSL integration from (t0, initial). Not copyable or movable: the driver
// keeps a pointer to system_, and system_ keeps `this` as its parameters.
class GslIntegration {
 public:
  GslIntegration(const ParticleSystem& particles, const GslSettings& settings, const State& initial, Real t0,
                 Real initial_step);
  GslIntegration(const GslIntegration&) = delete;
  GslIntegration& operator=(const GslIntegration&) = delete;
  ~GslIntegration() = default;

  [[nodiscard]] ReferenceSolution solve(std::span<const Real> times);

 private:
  static int function(double t, const double y[], double dydt[], void* params);
  static int jacobian(double t, const double y[], double* dfdy, double dfdt[], void* params);

  // A callback body: an exception is recorded (rethrown once GSL returns) and
  // reported as GSL_EBADFUNC, on which the driver returns at once.
  template <class Body>
  int guarded(Body&& body) noexcept {
    try {
      body();
      return GSL_SUCCESS;
    } catch (...) {
      if (!callback_error_) callback_error_ = std::current_exception();
      return GSL_EBADFUNC;
    }
  }

  [[nodiscard]] std::string describe() const;

  const ParticleSystem& particles_;
  GslSettings settings_;
  Index n_;
  Real t0_;
  State y_;
  State scratch_;
  std::vector<double> scale_abs_;
  long rhs_evaluations_ = 0;
  long jacobian_evaluations_ = 0;
  // msbdf: the seconds in the force and Jacobian evaluations
  // (SolverStatistics), timed only for it.
  bool timed_ = false;
  SampledTimer rhs_timer_;
  SampledTimer jacobian_timer_;
  std::exception_ptr callback_error_;
  gsl_odeiv2_system system_{};
  std::unique_ptr<gsl_odeiv2_driver, DriverDeleter> driver_;
};

GslIntegration::GslIntegration(const ParticleSystem& particles, const GslSettings& settings, const State& initial,
                               Real t0, Real initial_step)
    : particles_(particles),
      settings_(settings),
      n_(particles.size()),
      t0_(t0),
      y_(initial),
      scratch_(initial),
      scale_abs_(detail::absolute_tolerance_vector(n_, 1, settings.options)) {
  particles_.hold_pinned(y_);
  timed_ = settings_.stepper == Stepper::msbdf;
  system_.function = function;
  system_.jacobian = jacobian;
  system_.dimension = static_cast<std::size_t>(6 * n_);
  system_.params = this;
  driver_.reset(gsl_odeiv2_driver_alloc_scaled_new(&system_, stepper_type(settings_.stepper), initial_step,
                                                   settings_.atol, settings_.rtol, 1, 0, scale_abs_.data()));
  if (!driver_) {
    throw ReferenceFailure(stepper_name(settings_.stepper), "GSL_ENOMEM", t0_,
                           "gsl_odeiv2_driver_alloc_scaled_new returned NULL");
  }
  // The driver counts steps from 0 in every gsl_odeiv2_driver_apply: the cap
  // is per output interval, as documented for ReferenceOptions::max_steps.
  const int status = gsl_odeiv2_driver_set_nmax(driver_.get(), static_cast<unsigned long>(settings_.max_steps));
  if (status != GSL_SUCCESS) {
    throw ReferenceFailure(stepper_name(settings_.stepper), gsl_status_name(status), t0_, "gsl_odeiv2_driver_set_nmax");
  }
}

ReferenceSolution GslIntegration::solve(std::span<const Real> times) {
  ReferenceSolution out;
  out.times.assign(times.begin(), times.end());
  out.states.reserve(times.size());
  gsl_odeiv2_driver* d = driver_.get();
  double t = t0_;
  const auto start = std::chrono::steady_clock::now();
  for (const Real tout : times) {
    if (tout != t0_) {
      const int status = gsl_odeiv2_driver_apply(d, &t, tout, y_.data().data());
      if (status != GSL_SUCCESS) {
        if (callback_error_) std::rethrow_exception(callback_error_);
        throw ReferenceFailure(stepper_name(settings_.stepper), gsl_status_name(status), t,
                               std::string("gsl_odeiv2_driver_apply: ") + gsl_strerror(status));
      }
    }
    out.states.push_back(y_);
  }
  SolverStatistics& st = out.statistics;
  st.steps = static_cast<long>(d->e->count);
  st.error_test_failures = static_cast<long>(d->e->failed_steps);
  st.rhs_evaluations = rhs_evaluations_;
  st.jacobian_evaluations = jacobian_evaluations_;
  st.jacobian_storage = settings_.stepper == Stepper::msbdf ? static_cast<long>(36 * n_ * n_) : 0;
  if (timed_) {
    // msbdf factors and solves inside its stepper, unseen and uncounted:
    // its linear algebra is the rest of the solve (reference.hpp).
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    st.linear_setups = -1;
    st.linear_solves = -1;
    st.rhs_evaluation_seconds = rhs_timer_.typical();
    st.jacobian_evaluation_seconds = jacobian_timer_.typical();
    st.linear_algebra_seconds =
        std::max(0.0, total - static_cast<double>(rhs_evaluations_) * st.rhs_evaluation_seconds -
                          static_cast<double>(jacobian_evaluations_) * st.jacobian_evaluation_seconds);
  }
  out.relative_tolerance = settings_.rtol;
  out.absolute_tolerance = settings_.atol;
  out.settings = describe();
  return out;
}

std::string GslIntegration::describe() const {
  std::string s = std::string("GSL ") + GSL_VERSION + " odeiv2 driver, " + gsl_odeiv2_step_name(driver_->s);
  if (settings_.stepper == Stepper::msbdf) s += " (analytic dense Jacobian)";
  s += detail::tolerance_text(settings_.rtol, settings_.atol, settings_.options, settings_.max_steps);
  return s;
}

int GslIntegration::function(double t, const double y[], double dydt[], void* params) {
  auto& self = *static_cast<GslIntegration*>(params);
  return self.guarded([&] {
    // A stop request ends the solve here: the driver returns GSL_EBADFUNC
    // at once and solve() rethrows this.
    if (self.settings_.options.stop.stop_requested()) throw Interrupted();
    ++self.rhs_evaluations_;
    const Index n = self.n_;
    const ConstPointsMap x(y, 3, n);
    const ConstPointsMap v(y + 3 * n, 3, n);
    PointsMap dx(dydt, 3, n);
    PointsMap dv(dydt + 3 * n, 3, n);
    dx = v;
    if (!self.timed_) {
      self.particles_.accelerations(t, x, v, dv);
      return;
    }
    self.rhs_timer_.run([&] { self.particles_.accelerations(t, x, v, dv); });
  });
}

int GslIntegration::jacobian(double t, const double y[], double* dfdy, double dfdt[], void* params) {
  auto& self = *static_cast<GslIntegration*>(params);
  return self.guarded([&] {
    ++self.jacobian_evaluations_;
    self.jacobian_timer_.run([&] {
      const Index dim = 6 * self.n_;
      std::copy(y, y + dim, self.scratch_.data().data());
      std::fill(dfdy, dfdy + dim * dim, 0.0);
      std::fill(dfdt, dfdt + dim, 0.0);
      // GSL's dfdy is row-major: dfdy[r * dim + c] = d f_r / d y_c.
      detail::for_each_jacobian_entry(self.particles_, t, self.scratch_,
                                      [dfdy, dim](Index r, Index c, Real value) { dfdy[r * dim + c] += value; });
    });
  });
}

class GslReference final : public Reference {
 public:
  explicit GslReference(GslSettings settings) : settings_(std::move(settings)) { turn_gsl_error_handler_off(); }

  [[nodiscard]] std::string name() const override { return stepper_name(settings_.stepper); }

  [[nodiscard]] ReferenceSolution solve(const ParticleSystem& system, const State& initial, Real t0,
                                        std::span<const Real> times) const override {
    detail::check_initial_state(system, initial);
    detail::check_output_times(t0, times);
    if (system.size() == 0) throw std::invalid_argument(name() + ": the system has no particles");
    if (settings_.stepper == Stepper::msbdf && system.size() > defaults::kGslDenseMaxParticles) {
      throw std::invalid_argument(name() + ": the dense Jacobian of " + std::to_string(system.size()) +
                                  " particles is too large (at most " +
                                  std::to_string(defaults::kGslDenseMaxParticles) + "); use cvode-bdf");
    }
    // A small first step that the controller grows within a few steps.
    const Real span = times.empty() ? Real{0} : times.back() - t0;
    const Real initial_step = span > 0 ? Real{1e-6} * span : Real{1e-6};
    GslIntegration integration(system, settings_, initial, t0, initial_step);
    return integration.solve(times);
  }

 private:
  GslSettings settings_;
};

std::unique_ptr<Reference> make_gsl(Stepper stepper, const ReferenceOptions& options) {
  detail::check_common_options(options, stepper_name(stepper));
  const Real tolerance = stepper == Stepper::rk8pd ? defaults::kGslRk8pdTolerance : defaults::kGslLowOrderTolerance;
  GslSettings s;
  s.stepper = stepper;
  s.rtol = options.relative_tolerance > 0 ? options.relative_tolerance : tolerance;
  s.atol = options.absolute_tolerance > 0 ? options.absolute_tolerance : tolerance;
  s.max_steps = options.max_steps > 0 ? options.max_steps : defaults::kMaxStepsPerOutput;
  // linear_solver and max_order are CVODE's: ignored here, so that one options
  // struct may serve every reference of a cross-check.
  s.options = options;
  return std::make_unique<GslReference>(std::move(s));
}

}  // namespace

namespace detail {

std::unique_ptr<Reference> make_gsl_rk8pd(const ReferenceOptions& options) { return make_gsl(Stepper::rk8pd, options); }
std::unique_ptr<Reference> make_gsl_rkf45(const ReferenceOptions& options) { return make_gsl(Stepper::rkf45, options); }
std::unique_ptr<Reference> make_gsl_msbdf(const ReferenceOptions& options) { return make_gsl(Stepper::msbdf, options); }

}  // namespace detail

}  // namespace odeval

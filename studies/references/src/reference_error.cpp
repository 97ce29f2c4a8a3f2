#include <odeval/core/scalar_cast.hpp>
#include <odeval/problems/closed_form.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/reference_error.hpp>

#include <odeval/core/number_text.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace odeval::references {

namespace {

constexpr const char* kExtended = "rkf78-long-double";

Real extended_default_tolerance() { return reference_entry(kExtended).default_tolerance; }

// The tolerance `name` runs at for `request`.
Real tolerance_for(const std::string& name, const ReferenceRequest& request) {
  return request.tolerance > 0 ? request.tolerance : reference_entry(name).default_tolerance;
}

// The extended reference's self-convergence tolerance: tau / 1000, not
// below long double's reach; on a stiff problem tau / 10, where its fastest
// modes hold every tolerance's steps near the controller's limit and a
// thousandth would cost minutes (the stiff cloth: 2.6 s at 1e-16, 4.4 s at
// 1e-17, 38 s at 1e-18).
Real finest_extended(const Problem& p, Real tau) {
  return std::max(p.stiffness == Stiffness::stiff ? tau / 10 : tau / 1000, kExtendedFinestTolerance);
}

// Half an ulp of the largest coordinate, in scales: a solution stored in
// double is no more accurate than that, however accurate the solver.
Real half_ulp(Real largest, Real scale) {
  return (std::nextafter(largest, std::numeric_limits<Real>::infinity()) - largest) / 2 / scale;
}

// The estimate of ref's error from a more accurate solution `other` at the
// same times: their difference, and never below the rounding of ref's
// states to double (two solutions rounded alike can differ by nothing).
ReferenceError difference(const ProblemReference& ref, const std::vector<State>& other, const Scales& scales,
                          std::string method) {
  ReferenceError e;
  e.position = 0;
  e.velocity = 0;
  for (std::size_t k = 0; k < ref.states.size(); ++k) {
    const State& s = ref.states[k];
    const Real x = s.x().size() ? s.x().cwiseAbs().maxCoeff() : 0;
    const Real v = s.v().size() ? s.v().cwiseAbs().maxCoeff() : 0;
    e.position = std::max({e.position, position_error(s, other[k], scales), half_ulp(x, scales.length)});
    e.velocity = std::max({e.velocity, velocity_error(s, other[k], scales), half_ulp(v, scales.velocity)});
  }
  e.method = std::move(method);
  return e;
}

// The closed form in double against its long double evaluation, the
// difference taken in long double.
ReferenceError closed_form_error(const Problem& p, const ProblemReference& ref) {
  ReferenceError e;
  if (!p.closed_form) {
    e.method = "not measured: the closed form is given as code only, with no long double evaluation";
    return e;
  }
  const auto exact = make_exact_solution<long double>(*p.closed_form, p.system, p.initial, p.t0);
  long double ep = 0, ev = 0;
  for (std::size_t k = 0; k < ref.times.size(); ++k) {
    const BasicState<long double> truth = exact(ref.times[k]);
    const BasicState<long double> here = scalar_cast<long double>(ref.states[k]);
    ep = std::max(ep, (here.x() - truth.x()).colwise().norm().maxCoeff());
    ev = std::max(ev, (here.v() - truth.v()).colwise().norm().maxCoeff());
  }
  e.position = static_cast<Real>(ep / p.scales.length);
  e.velocity = static_cast<Real>(ev / p.scales.velocity);
  e.method = "closed form in double against long double";
  return e;
}

bool has_long_double_forces(const Problem& p) {
  try {
    (void)scalar_cast<long double>(p.system);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace

std::string reference_error_plan(const Problem& p, const std::string& name, const ReferenceRequest& request) {
  if (name == "closed-form") return "closed form in double against long double";
  const Real tau = tolerance_for(name, request);
  if (name == kExtended) return "self-convergence at " + number_text(finest_extended(p, tau), 6);
  if (has_long_double_forces(p))
    return std::string("against ") + kExtended + " at " + number_text(extended_default_tolerance(), 6);
  if (tau >= kDoubleSelfConvergenceTolerance) return "self-convergence at " + number_text(tau / 1000, 6);
  return "none";
}

ReferenceError measure_reference_error(const Problem& p, const ProblemReference& ref, const ReferenceRequest& request,
                                       std::stop_token stop) {
  const auto start = std::chrono::steady_clock::now();
  ReferenceError e;
  const auto other = [&](const std::string& name, Real tolerance) {
    ReferenceRequest r{name, false, request.max_steps, tolerance, request.vector};
    return solve_problem_reference(p, ref.times, r, stop);
  };
  const auto compared = [&](const ProblemReference& o, std::string method) {
    if (!o.ok()) {
      ReferenceError failed;
      failed.method = "not measured: " + o.failure;
      return failed;
    }
    return difference(ref, o.states, p.scales, std::move(method));
  };
  if (ref.name == "closed-form") {
    e = closed_form_error(p, ref);
  } else if (ref.name == kExtended) {
    const Real tau = tolerance_for(kExtended, request);
    const Real fine = finest_extended(p, tau);
    e = compared(other(kExtended, fine), "self-convergence: " + std::string(kExtended) + " at " + number_text(tau, 6) +
                                             " against " + number_text(fine, 6));
  } else if (has_long_double_forces(p)) {
    e = compared(other(kExtended, 0),
                 std::string("against ") + kExtended + " at " + number_text(extended_default_tolerance(), 6));
  } else {
    const Real tau = tolerance_for(ref.name, request);
    if (!(tau >= kDoubleSelfConvergenceTolerance)) {
      e.method =
          "not measured: the forces have no long double evaluation, and a double solver's "
          "self-convergence needs a tolerance of " +
          number_text(kDoubleSelfConvergenceTolerance, 6) + " or looser (this one: " + number_text(tau, 6) + ")";
    } else {
      e = compared(other(ref.name, tau / 1000), "self-convergence: " + ref.name + " at " + number_text(tau, 6) +
                                                    " against " + number_text(tau / 1000, 6));
    }
  }
  e.seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  return e;
}

}  // namespace odeval::references

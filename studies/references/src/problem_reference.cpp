#include <odeval/core/integrate.hpp>
#include <odeval/references/metrics.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/references/reference_error.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace odeval::references {

std::string default_reference(const Problem& p) {
  if (p.exact) return "closed-form";
  return p.stiffness == Stiffness::stiff ? "gsl-rk8pd" : "rkf78-long-double";
}

ReferenceOptions reference_options(const Problem& p) {
  ReferenceOptions o;
  o.length_scale = p.scales.length;
  o.velocity_scale = p.scales.velocity;
  return o;
}

ReferenceOptions reference_options(const Problem& p, const ReferenceRequest& request) {
  ReferenceOptions o = reference_options(p);
  o.max_steps = request.max_steps;
  o.relative_tolerance = request.tolerance;
  o.absolute_tolerance = request.tolerance;
  o.vector = request.vector;
  return o;
}

std::unique_ptr<Reference> make_problem_reference(const Problem& p, const std::string& name,
                                                  const ReferenceOptions& options) {
  if (name == "closed-form") {
    if (!p.exact) throw std::invalid_argument("problem " + p.name + " has no closed form; use " + reference_names());
    return make_closed_form_reference(p.exact);
  }
  return make_reference(name, options);
}

std::vector<Real> output_times(Real t0, Real t_end, Real interval) {
  std::vector<Real> times;
  // The driver's rule (plan_steps): a span that the convergence study takes
  // as a multiple of the interval gets its last output time at its end.
  const std::int64_t n = whole_steps(t0, t_end, interval);
  for (std::int64_t k = 1; k <= n; ++k) times.push_back(t0 + static_cast<Real>(k) * interval);
  return times;
}

ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times,
                                         const ReferenceRequest& request, std::stop_token stop) {
  ProblemReference out;
  out.problem = p.name;
  out.name = request.name.empty() ? default_reference(p) : request.name;
  out.times = times;  // kept where the solver fails
  ReferenceOptions options = reference_options(p, request);
  options.stop = stop;
  // Unknown names throw: a usage error.
  const auto reference = make_problem_reference(p, out.name, options);
  const auto start = std::chrono::steady_clock::now();
  try {
    ReferenceSolution sol = reference->solve(p.system, p.initial, p.t0, times);
    out.solve_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    static_cast<ReferenceSolution&>(out) = std::move(sol);
  } catch (const ReferenceFailure& e) {
    out.solve_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    out.failure = e.what();
    return out;
  }
  if (request.measure_error) out.error = measure_reference_error(p, out, request, stop);
  return out;
}

ReferenceDifference reference_difference(const ProblemReference& a, const ProblemReference& b, const Scales& scales) {
  if (a.states.size() != b.states.size()) throw std::invalid_argument("reference_difference: different output times");
  ReferenceDifference d;
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    d.position = std::max(d.position, position_error(a.states[k], b.states[k], scales));
    d.velocity = std::max(d.velocity, velocity_error(a.states[k], b.states[k], scales));
  }
  return d;
}

}  // namespace odeval::references

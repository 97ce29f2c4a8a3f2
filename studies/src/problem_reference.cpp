#include <odeval/studies/metrics.hpp>
#include <odeval/studies/problem_reference.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace odeval {

std::string default_reference(const Problem& p) {
  if (p.exact) return "closed-form";
  return "gsl-rk8pd";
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

ReferenceOptions cross_check_options(const Problem& p, const ReferenceRequest& request) {
  ReferenceOptions o = reference_options(p);
  o.vector = request.vector;
  return o;
}

// The second opinion: a solver of another family than the first.
std::string second_reference(const Problem& p, const std::string& first) {
  if (first == "gsl-rk8pd") return p.stiffness == Stiffness::stiff ? "cvode-bdf" : "cvode-adams";
  return "gsl-rk8pd";
}

namespace {

std::unique_ptr<Reference> make_named(const Problem& p, const std::string& name, const ReferenceOptions& options) {
  if (name == "closed-form") {
    if (!p.exact) throw std::invalid_argument("problem " + p.name + " has no closed form; use " + reference_names());
    return make_closed_form_reference(p.exact);
  }
  return make_reference(name, options);
}

}  // namespace

std::vector<Real> output_times(Real t0, Real t_end, Real interval) {
  std::vector<Real> times;
  const auto n = static_cast<std::int64_t>(std::floor((t_end - t0) / interval * (1 + 1e-12)));
  for (std::int64_t k = 1; k <= n; ++k) times.push_back(t0 + static_cast<Real>(k) * interval);
  return times;
}

ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times, const std::string& name,
                                         bool cross_check, long max_steps) {
  return solve_problem_reference(p, times, ReferenceRequest{name, cross_check, max_steps, 0});
}

ProblemReference solve_problem_reference(const Problem& p, const std::vector<Real>& times,
                                         const ReferenceRequest& request, std::stop_token stop) {
  ProblemReference out;
  out.name = request.name.empty() ? default_reference(p) : request.name;
  out.times = times;
  out.agreement = std::numeric_limits<Real>::quiet_NaN();
  const auto with_stop = [&stop](ReferenceOptions o) {
    o.stop = stop;
    return o;
  };
  // Unknown names throw: a usage error.
  const auto reference = make_named(p, out.name, with_stop(reference_options(p, request)));
  const auto start = std::chrono::steady_clock::now();
  try {
    ReferenceSolution sol = reference->solve(p.system, p.initial, p.t0, times);
    out.solve_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    out.settings = sol.settings;
    out.states = std::move(sol.states);
    out.statistics = sol.statistics;
  } catch (const ReferenceFailure& e) {
    out.solve_seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    out.failure = e.what();
    return out;
  }
  out.resolution = out.name == "closed-form" ? Real{1e-14} : std::numeric_limits<Real>::quiet_NaN();
  if (!request.cross_check) return out;
  out.second_name = second_reference(p, out.name);
  try {
    const ReferenceSolution second = make_named(p, out.second_name, with_stop(cross_check_options(p, request)))
                                         ->solve(p.system, p.initial, p.t0, times);
    Real worst = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      worst = std::max(worst, position_error(second.states[k], out.states[k], p.scales));
    }
    out.agreement = worst;
  } catch (const ReferenceFailure& e) {
    out.second_name += " (failed: " + std::string(e.what()) + ")";
  }
  if (out.name != "closed-form") out.resolution = out.agreement;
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

}  // namespace odeval

#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/trajectories.hpp>

#include <cmath>

namespace odeval::runs {

using execution::integrate_interruptibly;
using execution::IntegratorChoice;
using execution::parallel_for;
using execution::RunControl;
using output::Cell;
using output::Table;
using references::ProblemReference;
using references::ReferenceRequest;
using references::solve_reference;

namespace {

void append_state(std::vector<Cell>& row, const State& s, Index particles) {
  for (Index i = 0; i < particles; ++i) {
    for (int c = 0; c < 3; ++c) row.emplace_back(i < s.size() ? Cell{s.x()(c, i)} : Cell{});
    for (int c = 0; c < 3; ++c) row.emplace_back(i < s.size() ? Cell{s.v()(c, i)} : Cell{});
  }
}

}  // namespace

Table trajectories_table(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                         int samples, const RunControl& control, const std::string& name) {
  Table t;
  t.name = name;
  t.title = "Sampled trajectories";
  t.columns = {"problem", "integrator", "dt", "t"};
  Index widest = 0;
  for (const auto& p : problems) widest = std::max(widest, p.system.size());
  for (Index i = 0; i < widest; ++i) {
    for (const char* c : {"x", "y", "z", "vx", "vy", "vz"}) t.columns.push_back(c + std::to_string(i));
  }
  // Runs: per problem, the reference then each integrator.
  const std::size_t per = integrators.size() + 1;
  std::vector<std::vector<std::vector<Cell>>> blocks(problems.size() * per);
  parallel_for(blocks.size(), control.jobs, control.stop, [&](std::size_t n) {
    const Problem& p = problems[n / per];
    const std::size_t which = n % per;
    const Real dt = p.run.dt_max;
    const std::int64_t steps = plan_steps(p.t0, p.run.t_end, dt).steps;
    const std::int64_t every = std::max<std::int64_t>(1, steps / samples);
    auto& rows = blocks[n];
    if (which == 0) {
      std::vector<Real> times;
      for (std::int64_t k = every; k <= steps; k += every) times.push_back(p.t0 + static_cast<Real>(k) * dt);
      const ProblemReference ref = solve_reference(control, p, times, ReferenceRequest{});
      if (!ref.ok()) return;
      for (std::size_t k = 0; k < times.size(); ++k) {
        std::vector<Cell> row = {p.name, std::string("reference"), dt, times[k]};
        append_state(row, ref.states[k], widest);
        rows.push_back(std::move(row));
      }
      return;
    }
    const IntegratorChoice& choice = integrators[which - 1];
    auto integrator = choice.make();
    State s = p.initial;
    integrate_interruptibly(control.stop, p.system, *integrator, s, p.t0, dt, steps,
                            [&](std::int64_t k, Real time, const State& st) {
                              if (k > 0 && k % every == 0) {
                                std::vector<Cell> row = {p.name, choice.name, dt, time};
                                append_state(row, st, widest);
                                rows.push_back(std::move(row));
                              }
                              return true;
                            });
  });
  for (auto& b : blocks) {
    for (auto& r : b) t.rows.push_back(std::move(r));
  }
  t.notes.push_back("Each integrator at the problem's coarsest ladder dt, sampled over its convergence span.");
  return t;
}

}  // namespace odeval::runs

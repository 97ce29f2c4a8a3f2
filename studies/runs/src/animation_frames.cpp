#include <odeval/core/forces/springs.hpp>
#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/references/problem_reference.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/animation_frames.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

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

// The ghost is drawn, not measured against: a tolerance of 1e-9 (of L and
// V) is far below a pixel and costs the reference a fraction of its default.
constexpr Real kGhostTolerance = 1e-9;

std::vector<std::pair<Index, Index>> spring_pairs(const Problem& p) {
  std::vector<std::pair<Index, Index>> pairs;
  std::vector<Spring> springs;
  for (const auto& force : p.system.forces()) force->append_springs(springs);
  for (const Spring& s : springs) pairs.emplace_back(std::min(s.i, s.j), std::max(s.i, s.j));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// A spring network over half its time scale (a rope or cloth swinging down
// from rest to hanging: its drape); other problems over their convergence
// span (an orbit and a half).
Real animation_end(const Problem& p) { return spring_pairs(p).empty() ? p.run.t_end : p.t0 + p.scales.time / 2; }

// Positions are for drawing: rounded to the decimal digit at or below 1e-4
// of the problem's length scale (far below a pixel), so that the frames of a
// cloth take a third of the room. k / 10^d is the double nearest that
// decimal, which the table writes with its few digits.
Real drawing_precision(const Problem& p) { return std::pow(10.0, std::floor(std::log10(1e-4 * p.scales.length))); }

Cell rounded(Real x, Real precision) {
  const Real r =
      precision < 1 ? std::round(x / precision) / std::round(1 / precision) : std::round(x / precision) * precision;
  return std::isfinite(r) ? Cell{r} : Cell{};
}

std::vector<Cell> frame_row(const Problem& p, const std::string& who, Real dt, std::int64_t frame, Real t,
                            const State* s, Index widest) {
  std::vector<Cell> row = {p.name, who, dt, frame, t};
  const Real precision = drawing_precision(p);
  for (Index i = 0; i < widest; ++i) {
    for (int c = 0; c < 3; ++c) {
      row.emplace_back(s != nullptr && i < s->size() ? rounded(s->x()(c, i), precision) : Cell{});
    }
  }
  return row;
}

}  // namespace

AnimationTables animation_tables(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                                 int frames, const RunControl& control, const std::string& name) {
  AnimationTables out;
  Table& t = out.frames;
  t.name = name;
  t.title = "Animation frames: positions at evenly spaced instants";
  t.markdown = false;  // hundreds of position columns: for machines only
  t.columns = {"problem", "integrator", "dt", "frame", "t"};
  Index widest = 0;
  for (const auto& p : problems) widest = std::max(widest, p.system.size());
  for (Index i = 0; i < widest; ++i) {
    for (const char* c : {"x", "y", "z"}) t.columns.push_back(c + std::to_string(i));
  }
  const std::size_t per = integrators.size() + 1;
  std::vector<std::vector<std::vector<Cell>>> blocks(problems.size() * per);
  parallel_for(blocks.size(), control.jobs, control.stop, [&](std::size_t n) {
    const Problem& p = problems[n / per];
    const std::size_t which = n % per;
    const Real dt = p.run.dt_max;
    const std::int64_t steps = plan_steps(p.t0, animation_end(p), dt).steps;
    const std::int64_t every = std::max<std::int64_t>(1, steps / frames);
    const std::int64_t last = std::min<std::int64_t>(frames, steps / every);
    auto& rows = blocks[n];
    if (which == 0) {
      std::vector<Real> times;
      for (std::int64_t k = 1; k <= last; ++k) times.push_back(p.t0 + static_cast<Real>(k * every) * dt);
      ReferenceRequest ghost;
      ghost.tolerance = kGhostTolerance;
      const ProblemReference ref = solve_reference(control, p, times, ghost);
      if (!ref.ok()) return;
      rows.push_back(frame_row(p, "reference", dt, 0, p.t0, &p.initial, widest));
      for (std::size_t k = 0; k < times.size(); ++k) {
        rows.push_back(
            frame_row(p, "reference", dt, static_cast<std::int64_t>(k) + 1, times[k], &ref.states[k], widest));
      }
      return;
    }
    const IntegratorChoice& choice = integrators[which - 1];
    auto integrator = choice.make();
    State s = p.initial;
    integrate_interruptibly(control.stop, p.system, *integrator, s, p.t0, dt, last * every,
                            [&](std::int64_t k, Real time, const State& st) {
                              if (k % every == 0)
                                rows.push_back(frame_row(p, choice.name, dt, k / every, time, &st, widest));
                              return true;
                            });
    // A diverged run stops: its later frames are there, without positions.
    for (auto k = static_cast<std::int64_t>(rows.size()); k <= last; ++k) {
      rows.push_back(frame_row(p, choice.name, dt, k, p.t0 + static_cast<Real>(k * every) * dt, nullptr, widest));
    }
  });
  for (auto& b : blocks) {
    for (auto& r : b) t.rows.push_back(std::move(r));
  }
  t.notes.push_back(
      "Positions only (rounded to 1e-4 of the length scale or finer), frame 0 the initial state; spring networks "
      "over half their time scale, other problems over their convergence span; each integrator at the coarsest "
      "ladder dt (cloth-stiff: the frame time 1/60 s); the reference at tolerance 1e-9, for drawing.");

  Table& sp = out.springs;
  sp.name = name + "_springs";
  sp.title = "The springs of the animated problems (particle pairs)";
  sp.markdown = false;
  sp.columns = {"problem", "i", "j"};
  for (const auto& p : problems) {
    for (const auto& [i, j] : spring_pairs(p)) sp.rows.push_back({p.name, std::int64_t{i}, std::int64_t{j}});
  }
  sp.notes.push_back("One row per spring, i < j: the lines the report draws between particles.");
  return out;
}

}  // namespace odeval::runs

#pragma once
// Positions of every particle at a few evenly spaced instants, each
// integrator beside the reference, and the springs that join them: what the
// report's animations and mesh frames draw. Positions only (no velocities),
// so a cloth's frames stay small.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>

#include <vector>

namespace odeval::runs {

struct AnimationTables {
  // Rows (problem, integrator, dt, frame, t, x0, y0, z0, x1, ...): frame 0 is
  // the initial state, then `frames` instants to the span's end; the
  // reference's rows have integrator "reference". A run that diverged has
  // empty positions from the frame after its divergence on.
  output::Table frames;
  // Rows (problem, i, j): the springs of the problems that have them.
  output::Table springs;
};

// The span is half the problem's time scale for spring networks (the swing
// down to hanging) and its convergence span otherwise; the step is the
// problem's coarsest ladder dt (on cloth-stiff the frame time 1/60 s, where
// explicit methods fail). `name` names the frames table, `name` + "_springs"
// the springs.
[[nodiscard]] AnimationTables animation_tables(const std::vector<Problem>& problems,
                                               const std::vector<execution::IntegratorChoice>& integrators, int frames,
                                               const execution::RunControl& control, const std::string& name);

}  // namespace odeval::runs

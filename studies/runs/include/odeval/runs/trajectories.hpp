#pragma once
// Sampled trajectories of each integrator beside the reference, for the
// report's phase portraits, orbits and cloth frames.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>

#include <vector>

namespace odeval::runs {

// One table, rows (problem, integrator, dt, t, x0, y0, z0, vx0, ...); the
// reference's rows have integrator "reference". `samples` rows per run over
// the problem's convergence span at its coarsest ladder dt (where the
// integrators differ visibly).
[[nodiscard]] output::Table trajectories_table(const std::vector<Problem>& problems,
                                               const std::vector<execution::IntegratorChoice>& integrators, int samples,
                                               const execution::RunControl& control,
                                               const std::string& name = "trajectories");

}  // namespace odeval::runs

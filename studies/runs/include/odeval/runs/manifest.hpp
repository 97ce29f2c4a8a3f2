#pragma once
// The manifest every output carries: what was run, on what, with what.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/build_info.hpp>
#include <odeval/problems/problem.hpp>
#include <odeval/references/problem_reference.hpp>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace odeval::runs {

// The problems' parameters, the integrators, the library versions (SUNDIALS,
// GSL, Eigen), the compiler, the git revision and the command line.
[[nodiscard]] nlohmann::json make_manifest(const std::vector<Problem>& problems,
                                           const std::vector<execution::IntegratorChoice>& integrators,
                                           const std::string& command_line);

// The references a study used, per problem, with their settings (method,
// tolerances), their measured errors, how they were measured, and the
// seconds each solve and measurement took.
[[nodiscard]] nlohmann::json describe_references(const std::vector<references::ProblemReference>& references);
// The same, of references a study shares with its cases (the convergence study's).
[[nodiscard]] nlohmann::json describe_references(
    const std::vector<std::shared_ptr<const references::ProblemReference>>& references);

}  // namespace odeval::runs

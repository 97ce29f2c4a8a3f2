#pragma once
// The scalar a study's case steps in (docs/precision.md). A float case rounds
// the problem's system and initial state to float once (scalar_cast), steps
// in float and is measured, converted back to double, against the same
// double reference as the double case. The plugin ABI stays double.

#include <odeval/execution/study_inputs.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace odeval::runs {

enum class Precision { double_precision, float_precision };

// "double", "float".
[[nodiscard]] const char* precision_name(Precision p);

// The machine epsilon of p's scalar (2^-52, 2^-23): the unit of its rounding.
[[nodiscard]] Real precision_epsilon(Precision p);

// The value of --precision: "double", "float" or "both" (double, then
// float). Throws std::invalid_argument naming --precision otherwise.
[[nodiscard]] std::vector<Precision> parse_precisions(std::string_view text);

[[nodiscard]] bool includes_float(const std::vector<Precision>& precisions);

// The cases a study runs in float when its precisions include float: every
// problem and integrator where a list is empty, else only those it names.
struct FloatSubset {
  std::vector<std::string> problems;
  std::vector<std::string> integrators;
  [[nodiscard]] bool includes(const std::string& problem, const std::string& integrator) const;
};

// Whether the case (problem, integrator) runs in `p`: double always, float
// where `subset` includes it.
[[nodiscard]] bool runs_in(Precision p, const FloatSubset& subset, const std::string& problem,
                           const std::string& integrator);

// Before a study runs anything: throws std::invalid_argument when
// `precisions` is empty, or includes float and an integrator has no float
// form (naming them) or a problem's forces have no float evaluation, among
// the cases `subset` runs in float.
void require_precisions(const std::vector<Precision>& precisions, const std::vector<Problem>& problems,
                        const std::vector<execution::IntegratorChoice>& integrators, const FloatSubset& subset = {});

// The manifest's "precisions": their names, in order.
[[nodiscard]] nlohmann::json precisions_json(const std::vector<Precision>& precisions);

}  // namespace odeval::runs

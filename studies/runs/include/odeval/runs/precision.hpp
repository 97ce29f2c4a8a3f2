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

// One case of a study over problems x integrators x precisions.
struct CaseSlot {
  std::size_t problem, integrator, precision;  // indices into the study's lists
  std::int64_t index;                          // its case number in the unsharded run
};

// The cases a study runs, in `control`'s shard: double always, float where
// `subset` includes the case, numbered (precision * problems + problem) *
// integrators + integrator. The precision outermost: a double case has the
// number it has in a run of double alone, so asking for float too leaves the
// double rows as they were, and the float rows follow them.
[[nodiscard]] std::vector<CaseSlot> study_cases(const std::vector<Problem>& problems,
                                                const std::vector<execution::IntegratorChoice>& integrators,
                                                const std::vector<Precision>& precisions, const FloatSubset& subset,
                                                const execution::RunControl& control);

// Before a study runs anything: throws std::invalid_argument when
// `precisions` is empty, or includes float and an integrator has no float
// form (naming them) or a problem's forces have no float evaluation, among
// the cases `subset` runs in float.
void require_precisions(const std::vector<Precision>& precisions, const std::vector<Problem>& problems,
                        const std::vector<execution::IntegratorChoice>& integrators, const FloatSubset& subset = {});

// The manifest's "precisions": their names, in order.
[[nodiscard]] nlohmann::json precisions_json(const std::vector<Precision>& precisions);

}  // namespace odeval::runs

#include <odeval/core/scalar_cast.hpp>
#include <odeval/runs/precision.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace odeval::runs {

const char* precision_name(Precision p) { return p == Precision::float_precision ? "float" : "double"; }

Real precision_epsilon(Precision p) {
  return p == Precision::float_precision ? static_cast<Real>(std::numeric_limits<float>::epsilon())
                                         : std::numeric_limits<Real>::epsilon();
}

std::vector<Precision> parse_precisions(std::string_view text) {
  if (text == "double") return {Precision::double_precision};
  if (text == "float") return {Precision::float_precision};
  if (text == "both") return {Precision::double_precision, Precision::float_precision};
  throw std::invalid_argument("--precision: expected double, float or both, got '" + std::string(text) + "'");
}

bool includes_float(const std::vector<Precision>& precisions) {
  return std::find(precisions.begin(), precisions.end(), Precision::float_precision) != precisions.end();
}

namespace {

bool names(const std::vector<std::string>& list, const std::string& name) {
  return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
}

}  // namespace

bool FloatSubset::includes(const std::string& problem, const std::string& integrator) const {
  return names(problems, problem) && names(integrators, integrator);
}

bool runs_in(Precision p, const FloatSubset& subset, const std::string& problem, const std::string& integrator) {
  return p == Precision::double_precision || subset.includes(problem, integrator);
}

void require_precisions(const std::vector<Precision>& precisions, const std::vector<Problem>& problems,
                        const std::vector<execution::IntegratorChoice>& integrators, const FloatSubset& subset) {
  if (precisions.empty()) throw std::invalid_argument("--precision: expected double, float or both");
  if (!includes_float(precisions)) return;
  std::string without;
  for (const auto& i : integrators) {
    if (!i.make_float && names(subset.integrators, i.name)) without += (without.empty() ? "" : ", ") + i.name;
  }
  if (!without.empty()) {
    throw std::invalid_argument("--precision: no float form of " + without +
                                " (only the explicit methods and xpbd exist in float; name them with --integrator)");
  }
  for (const auto& p : problems) {
    if (names(subset.problems, p.name)) (void)scalar_cast<float>(p.system);  // throws on a force with no float form
  }
}

std::vector<CaseSlot> study_cases(const std::vector<Problem>& problems,
                                  const std::vector<execution::IntegratorChoice>& integrators,
                                  const std::vector<Precision>& precisions, const FloatSubset& subset,
                                  const execution::RunControl& control) {
  std::vector<CaseSlot> cases;
  const std::size_t per_precision = problems.size() * integrators.size();
  for (std::size_t k = 0; k < precisions.size(); ++k) {
    for (std::size_t i = 0; i < problems.size(); ++i) {
      for (std::size_t j = 0; j < integrators.size(); ++j) {
        if (!runs_in(precisions[k], subset, problems[i].name, integrators[j].name)) continue;
        const auto index = static_cast<std::int64_t>(k * per_precision + i * integrators.size() + j);
        if (execution::in_shard(control, static_cast<std::size_t>(index))) cases.push_back({i, j, k, index});
      }
    }
  }
  return cases;
}

nlohmann::json precisions_json(const std::vector<Precision>& precisions) {
  nlohmann::json names = nlohmann::json::array();
  for (Precision p : precisions) names.push_back(precision_name(p));
  return names;
}

}  // namespace odeval::runs

#pragma once
// The cross-check of the references (docs/references.md): every numerical
// reference against the most accurate solution there is on each problem
// (the closed form; else rkf78-long-double), whose own error is measured
// too, with the accuracy bar each must meet at its default tolerance.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/table.hpp>
#include <odeval/references/problem_reference.hpp>

#include <optional>
#include <string>
#include <vector>

namespace odeval::runs {

struct CrosscheckSettings {
  // The references to check; empty: every catalog reference whose pairing
  // with the problem makes sense (see skip_reason), the problem's default
  // reference always among them.
  std::vector<std::string> references;
  bool all_pairings = false;    // check the pairings that make no sense too
  std::optional<Real> periods;  // span in time scales; default: see crosscheck_span
};

// The span a problem is checked over: `periods` time scales when given;
// else 10 on a non-stiff problem and, on a stiff one, its convergence span
// (every explicit solver follows its fastest modes: over 10 swings of the
// stiff cloth, minutes).
[[nodiscard]] Real crosscheck_span(const Problem& p, const CrosscheckSettings& s);

// Why `reference` on `p` is not worth checking, or empty when it is.
[[nodiscard]] std::string skip_reason(const Problem& p, const std::string& reference);

// The largest scaled position or velocity error `reference` may have against
// the truth on `p` at its default tolerance: the accuracy measured on the
// built-in problems, with a margin (docs/references.md).
[[nodiscard]] Real crosscheck_bound(const Problem& p, const std::string& reference);

struct CrosscheckCase {
  std::string problem;
  std::string reference;
  std::string against;  // the truth's name
  std::string skipped;  // why not checked; empty when checked
  references::ReferenceDifference error;
  references::ReferenceError truth_error;  // the truth's own error, measured
  Real bound = 0;
  SolverStatistics statistics;
  Real seconds = 0;
  std::string failure;  // the reference's (or the truth's) failure
  [[nodiscard]] bool passes() const;
};

struct CrosscheckResult {
  std::vector<CrosscheckCase> cases;
  std::vector<references::ProblemReference> truths;  // one per problem
  [[nodiscard]] output::Table table() const;
  [[nodiscard]] bool all_pass() const;
};

// Throws std::invalid_argument on an unknown reference name or a bad span.
[[nodiscard]] CrosscheckResult run_crosscheck(const std::vector<Problem>& problems, const CrosscheckSettings& settings,
                                              const execution::RunControl& control);

}  // namespace odeval::runs

#pragma once
// Factories of the numerical references (private to the library); catalog.cpp
// registers each with one line. Every factory validates its options and throws
// std::invalid_argument on bad ones.

#include <odeval/reference/reference.hpp>

#include <memory>

namespace odeval::detail {

[[nodiscard]] std::unique_ptr<Reference> make_cvode_adams(const ReferenceOptions& options);
[[nodiscard]] std::unique_ptr<Reference> make_cvode_bdf(const ReferenceOptions& options);
[[nodiscard]] std::unique_ptr<Reference> make_gsl_rk8pd(const ReferenceOptions& options);
[[nodiscard]] std::unique_ptr<Reference> make_gsl_rkf45(const ReferenceOptions& options);
[[nodiscard]] std::unique_ptr<Reference> make_gsl_msbdf(const ReferenceOptions& options);
[[nodiscard]] std::unique_ptr<Reference> make_rkf78_long_double(const ReferenceOptions& options);

}  // namespace odeval::detail

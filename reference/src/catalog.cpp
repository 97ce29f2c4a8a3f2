// The catalog of numerical references: one registration line per reference.

#include <odeval/reference/reference.hpp>

#include "defaults.hpp"
#include "factories.hpp"

#include <gsl/gsl_version.h>
#include <sundials/sundials_config.h>

#include <array>
#include <stdexcept>

namespace odeval {

namespace {

// A function-local constant: built on first use, so no static-initialization
// order issue for callers at namespace scope, and immutable afterwards.
const std::array<ReferenceEntry, 6>& catalog() {
  static const std::array<ReferenceEntry, 6> entries{{
      {"cvode-adams", "CVODE Adams-Moulton (orders 1-12), fixed-point iteration: non-stiff problems, orbits",
       defaults::kCvodeRelativeTolerance, detail::make_cvode_adams},
      {"cvode-bdf", "CVODE BDF (orders 1-5), Newton with dense, KLU or SPGMR linear solver: stiff springs",
       defaults::kCvodeRelativeTolerance, detail::make_cvode_bdf},
      {"gsl-rk8pd", "GSL odeiv2 Runge-Kutta Prince-Dormand 8(9): the default GSL reference",
       defaults::kGslRk8pdTolerance, detail::make_gsl_rk8pd},
      {"gsl-rkf45", "GSL odeiv2 Runge-Kutta-Fehlberg 4(5)", defaults::kGslLowOrderTolerance, detail::make_gsl_rkf45},
      {"gsl-msbdf", "GSL odeiv2 multistep BDF (orders 1-5) with the analytic dense Jacobian",
       defaults::kGslLowOrderTolerance, detail::make_gsl_msbdf},
      {"rkf78-long-double",
       "Boost.Odeint Runge-Kutta-Fehlberg 7(8) in long double (64-bit mantissa): the extended-precision reference",
       defaults::kExtendedTolerance, detail::make_rkf78_long_double},
  }};
  return entries;
}

}  // namespace

std::span<const ReferenceEntry> reference_catalog() { return catalog(); }

std::string reference_names(std::string_view separator) {
  std::string names;
  for (const ReferenceEntry& entry : catalog()) {
    if (!names.empty()) names += separator;
    names += entry.name;
  }
  return names;
}

const ReferenceEntry& reference_entry(std::string_view name) {
  for (const ReferenceEntry& entry : catalog()) {
    if (entry.name == name) return entry;
  }
  throw std::invalid_argument("unknown reference '" + std::string(name) + "'; expected one of: " + reference_names());
}

std::unique_ptr<Reference> make_reference(std::string_view name, const ReferenceOptions& options) {
  return reference_entry(name).make(options);
}

std::string reference_library_versions() {
  return std::string("SUNDIALS ") + SUNDIALS_VERSION + ", GSL " + GSL_VERSION;
}

}  // namespace odeval

#pragma once
// odeval's own N_Vector: a contiguous array of reals, compiled with the
// project's flags (Debian 12 builds SUNDIALS 6.4.1 without optimisation, and
// CVODE's cost beyond the right-hand side is almost all vector operations).
//
// Results: every operation performs, element by element, the same floating-
// point operations in the same order as SUNDIALS' serial vector (including
// its special cases: N_VLinearSum with a == b computes a (x + y), not
// a x + b y), and the fused operations the same as SUNDIALS' generic
// fallbacks that the serial vector runs (its fused operations are disabled by
// default). Reductions are sequential sums, as in the serial vector (the
// library is compiled with -ffp-contract=off, so no FMA changes a rounding).
// A CVODE run is then bit for bit the same with either vector; the tests
// check it (tests/reference/contiguous_vector_test.cpp).
//
// Operations: all the standard ones, their local-reduction variants, and the
// fused N_VLinearCombination and N_VScaleAddMulti (CVODE's Nordsieck
// updates: one pass over the data instead of one per term). The vector-array
// operations are left to SUNDIALS' generic loops over the operations above.
//
// ID: SUNDIALS_NVEC_CUSTOM. The content is not the serial vector's, so the
// vector must never claim SUNDIALS_NVEC_SERIAL (a consumer that sees that ID
// may read NV_DATA_S or call the N_V*_Serial functions on it). SUNDIALS'
// dense and KLU linear solvers refuse a non-serial vector in their
// constructors; they read only its ID and length there, and at solve time use
// only N_VScale and N_VGetArrayPointer (SUNDIALS 6.4.1), so a caller may pass
// them a serial template vector of the same length (make_vector(serial, ...))
// and solve with this one. SPGMR and the fixed-point and Newton nonlinear
// solvers use the generic operations only.

#include <odeval/core/real.hpp>

#include <odeval/sundials/handles.hpp>

#include <optional>
#include <string_view>

namespace odeval::sundials {

// Which N_Vector implementation CVODE runs on.
enum class VectorKind {
  odeval,  // this file's contiguous vector (the default)
  serial,  // SUNDIALS' serial vector (N_VMake_Serial / N_VNew_Serial)
};

// "odeval" or "sundials-serial".
[[nodiscard]] std::string_view vector_kind_name(VectorKind kind);
// The kind named by `name`; nullopt for any other name.
[[nodiscard]] std::optional<VectorKind> parse_vector_kind(std::string_view name);

// A vector of `length` reals over caller-owned storage (zero copy; `data`
// must outlive the vector). Its clones own their storage. nullptr on failure.
[[nodiscard]] VectorPtr make_contiguous_vector(sunindextype length, Real* data, SUNContext context);
// A vector that owns `length` uninitialised reals. nullptr on failure.
[[nodiscard]] VectorPtr make_owned_contiguous_vector(sunindextype length, SUNContext context);
// Whether v is one of this file's vectors (or a clone of one).
[[nodiscard]] bool is_contiguous_vector(N_Vector v);

// The vector of `kind` over caller-owned storage, or owning its storage.
[[nodiscard]] VectorPtr make_vector(VectorKind kind, sunindextype length, Real* data, SUNContext context);
[[nodiscard]] VectorPtr make_owned_vector(VectorKind kind, sunindextype length, SUNContext context);

}  // namespace odeval::sundials

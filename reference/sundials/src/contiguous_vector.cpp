// odeval's contiguous N_Vector (see contiguous_vector.hpp for what it
// guarantees). Every operation is a plain loop over the arrays, which the
// compiler vectorises; reductions stay sequential so that they round as
// SUNDIALS' serial vector does. All operations are called from C: none may
// throw (the only allocation, in clone, is caught).

#include <odeval/sundials/contiguous_vector.hpp>

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

static_assert(std::is_same_v<sunrealtype, odeval::Real>, "SUNDIALS is built for another real type than odeval::Real");

namespace odeval::sundials {

namespace {

struct Content {
  sunindextype length = 0;
  Real* data = nullptr;
  std::unique_ptr<Real[]> storage;  // set when the vector owns its data
};

Content& content(N_Vector v) { return *static_cast<Content*>(v->content); }
Real* data(N_Vector v) { return content(v).data; }
std::ptrdiff_t length(N_Vector v) { return static_cast<std::ptrdiff_t>(content(v).length); }

// Fused operations work through the data in blocks that stay in L1 while
// every term is applied to them: the same element-wise operations in the same
// order per element as one pass per term, so the same roundings.
constexpr std::ptrdiff_t kBlock = 512;

// --- constructors, destructor, utilities ---

N_Vector_ID get_vector_id(N_Vector /*v*/) { return SUNDIALS_NVEC_CUSTOM; }

void attach_operations(N_Vector v);

// An empty N_Vector (ops and content, no data) of `length`; nullptr on failure.
N_Vector new_empty(sunindextype length, SUNContext context) noexcept {
  N_Vector v = N_VNewEmpty(context);
  if (v == nullptr) return nullptr;
  attach_operations(v);
  auto* c = new (std::nothrow) Content;
  if (c == nullptr) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  c->length = length;
  v->content = c;
  return v;
}

void destroy(N_Vector v) {
  if (v == nullptr) return;
  delete static_cast<Content*>(v->content);
  v->content = nullptr;
  N_VFreeEmpty(v);
}

N_Vector allocate_data(N_Vector v) noexcept {
  if (v == nullptr) return nullptr;
  Content& c = content(v);
  if (c.length > 0) {
    c.storage.reset(new (std::nothrow) Real[static_cast<std::size_t>(c.length)]);
    if (!c.storage) {
      destroy(v);
      return nullptr;
    }
    c.data = c.storage.get();
  }
  return v;
}

N_Vector clone_empty(N_Vector w) { return new_empty(content(w).length, w->sunctx); }
N_Vector clone(N_Vector w) { return allocate_data(clone_empty(w)); }

void space(N_Vector v, sunindextype* real_words, sunindextype* integer_words) {
  *real_words = content(v).length;
  *integer_words = 1;
}

sunrealtype* get_array_pointer(N_Vector v) { return data(v); }

void set_array_pointer(sunrealtype* p, N_Vector v) {
  if (content(v).length > 0) content(v).data = p;
}

sunindextype get_length(N_Vector v) { return content(v).length; }

// --- standard operations (the serial vector's special cases, same roundings) ---

// y <- a x + y
void axpy(Real a, const Real* x, Real* y, std::ptrdiff_t n) {
  if (a == 1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    for (std::ptrdiff_t i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

// z = a x + b y on n elements, with N_VLinearSum_Serial's case analysis
// (a == b: a (x + y); a == -b: a (x - y); +-1 coefficients: no product).
void linear_sum_n(Real a, const Real* x, Real b, const Real* y, Real* z, std::ptrdiff_t n) {
  if (b == 1 && z == y) return axpy(a, x, z, n);
  if (a == 1 && z == x) return axpy(b, y, z, n);
  if (a == 1 && b == 1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = x[i] + y[i];
  } else if (a == 1 && b == -1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = x[i] - y[i];
  } else if (a == -1 && b == 1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = y[i] - x[i];
  } else if (a == 1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = b * y[i] + x[i];
  } else if (b == 1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = a * x[i] + y[i];
  } else if (a == -1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = b * y[i] - x[i];
  } else if (b == -1) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = a * x[i] - y[i];
  } else if (a == b) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
  } else if (a == -b) {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
  } else {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
  }
}

void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  linear_sum_n(a, data(x), b, data(y), data(z), length(x));
}

void constant(sunrealtype c, N_Vector z) { std::fill_n(data(z), length(z), c); }

void product(N_Vector x, N_Vector y, N_Vector z) {
  const Real* xd = data(x);
  const Real* yd = data(y);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const Real* xd = data(x);
  const Real* yd = data(y);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

// z = c x on n elements (c = 1: a copy, the same value).
void scale_n(Real c, const Real* x, Real* z, std::ptrdiff_t n) {
  if (c == 1) {
    if (z != x) std::copy_n(x, n, z);
  } else {
    for (std::ptrdiff_t i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

void scale(sunrealtype c, N_Vector x, N_Vector z) { scale_n(c, data(x), data(z), length(x)); }

void absolute(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = 1 / xd[i];
}

void add_constant(N_Vector x, sunrealtype b, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

sunrealtype dot_product(N_Vector x, N_Vector y) {
  const Real* xd = data(x);
  const Real* yd = data(y);
  const std::ptrdiff_t n = length(x);
  Real sum = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

sunrealtype max_norm(N_Vector x) {
  const Real* xd = data(x);
  const std::ptrdiff_t n = length(x);
  Real max = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (std::abs(xd[i]) > max) max = std::abs(xd[i]);
  }
  return max;
}

// sum (x_i w_i)^2, sequentially.
sunrealtype weighted_square_sum(N_Vector x, N_Vector w) {
  const Real* xd = data(x);
  const Real* wd = data(w);
  const std::ptrdiff_t n = length(x);
  Real sum = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

// sum over id_i > 0 of (x_i w_i)^2, sequentially.
sunrealtype weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const Real* xd = data(x);
  const Real* wd = data(w);
  const Real* idd = data(id);
  const std::ptrdiff_t n = length(x);
  Real sum = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (idd[i] > 0) {
      const Real p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}

sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<Real>(content(x).length));
}

sunrealtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_mask(x, w, id) / static_cast<Real>(content(x).length));
}

sunrealtype minimum(N_Vector x) {
  const Real* xd = data(x);
  const std::ptrdiff_t n = length(x);
  Real min = xd[0];
  for (std::ptrdiff_t i = 1; i < n; ++i) {
    if (xd[i] < min) min = xd[i];
  }
  return min;
}

sunrealtype wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

sunrealtype l1_norm(N_Vector x) {
  const Real* xd = data(x);
  const std::ptrdiff_t n = length(x);
  Real sum = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) sum += std::abs(xd[i]);
  return sum;
}

void compare(sunrealtype c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  for (std::ptrdiff_t i = 0; i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1 : 0;
}

// z = 1 / x where x != 0 (z untouched where x == 0); false if some x == 0.
sunbooleantype inverse_test(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::ptrdiff_t n = length(x);
  sunbooleantype no_zero = SUNTRUE;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (xd[i] == 0) {
      no_zero = SUNFALSE;
    } else {
      zd[i] = 1 / xd[i];
    }
  }
  return no_zero;
}

// m_i = 1 where x_i violates constraint c_i (|c| = 2: x c > 0; |c| = 1:
// x c >= 0; 0: none), else 0; true when nothing is violated.
sunbooleantype constraint_mask(N_Vector c, N_Vector x, N_Vector m) {
  const Real* cd = data(c);
  const Real* xd = data(x);
  Real* md = data(m);
  const std::ptrdiff_t n = length(x);
  bool violated = false;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    md[i] = 0;
    if (cd[i] == 0) continue;
    const bool test =
        (std::abs(cd[i]) > Real{1.5} && xd[i] * cd[i] <= 0) || (std::abs(cd[i]) > Real{0.5} && xd[i] * cd[i] < 0);
    if (test) {
      md[i] = 1;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}

// min over denom_i != 0 of num_i / denom_i; SUN_BIG_REAL when every denom_i is 0.
sunrealtype min_quotient(N_Vector num, N_Vector denom) {
  const Real* nd = data(num);
  const Real* dd = data(denom);
  const std::ptrdiff_t n = length(num);
  bool first = true;
  Real min = SUN_BIG_REAL;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (dd[i] == 0) continue;
    const Real q = nd[i] / dd[i];
    if (first) {
      min = q;
      first = false;
    } else {
      min = min < q ? min : q;  // SUNMIN(min, q), NaN and signed zeros included
    }
  }
  return min;
}

// --- fused operations ---

// z = sum c_i X_i, as SUNDIALS' fallback computes it: z = c_0 X_0, then
// z = c_i X_i + z for i = 1 .. nvec - 1 (per element, so aliasing X_i == z
// behaves the same too).
int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  const std::ptrdiff_t n = length(z);
  Real* zd = data(z);
  for (std::ptrdiff_t start = 0; start < n; start += kBlock) {
    const std::ptrdiff_t m = std::min(kBlock, n - start);
    scale_n(c[0], data(X[0]) + start, zd + start, m);
    for (int i = 1; i < nvec; ++i) axpy(c[i], data(X[i]) + start, zd + start, m);
  }
  return 0;
}

// Z_i = a_i x + Y_i, i = 0 .. nvec - 1, as the fallback's N_VLinearSum(a_i,
// x, 1, Y_i, Z_i) calls compute it.
int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const std::ptrdiff_t n = length(x);
  const Real* xd = data(x);
  for (std::ptrdiff_t start = 0; start < n; start += kBlock) {
    const std::ptrdiff_t m = std::min(kBlock, n - start);
    for (int i = 0; i < nvec; ++i) linear_sum_n(a[i], xd + start, 1, data(Y[i]) + start, data(Z[i]) + start, m);
  }
  return 0;
}

void attach_operations(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvgetvectorid = get_vector_id;
  ops->nvclone = clone;
  ops->nvcloneempty = clone_empty;
  ops->nvdestroy = destroy;
  ops->nvspace = space;
  ops->nvgetarraypointer = get_array_pointer;
  ops->nvsetarraypointer = set_array_pointer;
  ops->nvgetlength = get_length;
  ops->nvgetlocallength = get_length;

  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvmin = minimum;
  ops->nvwl2norm = wl2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvcompare = compare;
  ops->nvinvtest = inverse_test;
  ops->nvconstrmask = constraint_mask;
  ops->nvminquotient = min_quotient;

  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;

  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvinvtestlocal = inverse_test;
  ops->nvconstrmasklocal = constraint_mask;
  ops->nvminquotientlocal = min_quotient;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_mask;
}

}  // namespace

std::string_view vector_kind_name(VectorKind kind) { return kind == VectorKind::odeval ? "odeval" : "sundials-serial"; }

std::optional<VectorKind> parse_vector_kind(std::string_view name) {
  if (name == "odeval") return VectorKind::odeval;
  if (name == "sundials-serial") return VectorKind::serial;
  return std::nullopt;
}

VectorPtr make_contiguous_vector(sunindextype length, Real* data, SUNContext context) {
  if (length < 0) return nullptr;
  VectorPtr v(new_empty(length, context));
  if (v && length > 0) content(v.get()).data = data;
  return v;
}

VectorPtr make_owned_contiguous_vector(sunindextype length, SUNContext context) {
  if (length < 0) return nullptr;
  return VectorPtr(allocate_data(new_empty(length, context)));
}

bool is_contiguous_vector(N_Vector v) { return v != nullptr && v->ops != nullptr && v->ops->nvlinearsum == linear_sum; }

VectorPtr make_vector(VectorKind kind, sunindextype length, Real* data, SUNContext context) {
  if (kind == VectorKind::serial) return VectorPtr(N_VMake_Serial(length, data, context));
  return make_contiguous_vector(length, data, context);
}

VectorPtr make_owned_vector(VectorKind kind, sunindextype length, SUNContext context) {
  if (kind == VectorKind::serial) return VectorPtr(N_VNew_Serial(length, context));
  return make_owned_contiguous_vector(length, context);
}

}  // namespace odeval::sundials

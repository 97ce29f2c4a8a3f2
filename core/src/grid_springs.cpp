#include <odeval/core/forces/grid_springs.hpp>

#include <odeval/core/number_text.hpp>
#include "spring_terms.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

// The AVX2 build of the kernel: x86-64 with GCC or Clang (function target
// attributes and __builtin_cpu_supports).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ODEVAL_GRID_AVX2 1
#else
#define ODEVAL_GRID_AVX2 0
#endif

namespace odeval {

namespace {

// The stencil kernel works on tiles of kTile base columns: it copies a
// tile's rows (with kHalo columns either side) out of the xyz-interleaved
// state into one array per component, computes each family's springs there
// with nothing but contiguous loads and stores (four springs per instruction
// with AVX2, two with SSE2), gathers the forces per component and adds them
// to f when no later row can reach the row. Interleaved, the compiler spent
// more shuffles unpacking xyz than arithmetic on the springs. A ring of
// kRows rows covers families with dj < kRows; the tile's buffers (43 KiB)
// live on the stack, so nothing is allocated and a force shared between
// threads holds no scratch. Families beyond these reaches take the edge
// list's per-spring loop.
constexpr Index kTile = 128;
constexpr Index kHalo = 8;
constexpr Index kRows = 4;
constexpr Index kWidth = kTile + 2 * kHalo;

// One row of a tile, by component: local column l holds grid column origin + l.
template <class S>
struct TileRow {
  alignas(32) S x[3][kWidth];
  alignas(32) S v[3][kWidth];
  alignas(32) S f[3][kWidth];
};

// A vector register's lanes of S: SSE2's 16 bytes, AVX2's 32.
template <class S>
constexpr int kBaselineLanes = static_cast<int>(16 / sizeof(S));
template <class S>
constexpr int kAvx2Lanes = static_cast<int>(32 / sizeof(S));

void check(bool ok, std::size_t family, const std::string& what) {
  if (!ok) throw std::invalid_argument("grid spring family " + std::to_string(family) + ": " + what);
}

std::string offset_text(Index di, Index dj) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + a
  // temporary string.
  std::string text = "(";
  text += std::to_string(di);
  text += ", ";
  text += std::to_string(dj);
  text += ")";
  return text;
}

// Where spring_forces puts the force g on the base of each spring s: into a
// buffer (Buffer: g[c][s] = g), or straight onto both ends (BothEnds:
// base[c][s] += g, far[c][s] -= g). Both ends only where they lie in
// different rows (dj > 0): within a row, in a (1, 0) family, spring s writes
// the column spring s + 1 writes too, a dependence that would keep the loop
// from vectorising.
template <class S>
struct Buffer {
  S* __restrict g[3];
};
template <class S>
struct BothEnds {
  S* __restrict base[3];
  S* __restrict far[3];
};

// The forces of m springs: base at local column `base` of row a, far end di
// columns on in row b. The formula of SpringNetwork::accumulate with 1 / r
// taken once (one division instead of three or four): the same figures to
// rounding.
template <bool Damped, class S, class Output>
[[gnu::always_inline]] inline void spring_forces(const TileRow<S>& a, const TileRow<S>& b, Index base, Index di,
                                                 Index m, const S* rest, S k, S nu, const Output& o) {
  constexpr bool kBothEnds = std::is_same_v<Output, BothEnds<S>>;
  const S *xa0 = a.x[0] + base, *xa1 = a.x[1] + base, *xa2 = a.x[2] + base;
  const S *xb0 = b.x[0] + base + di, *xb1 = b.x[1] + base + di, *xb2 = b.x[2] + base + di;
  const S *va0 = a.v[0] + base, *va1 = a.v[1] + base, *va2 = a.v[2] + base;
  const S *vb0 = b.v[0] + base + di, *vb1 = b.v[1] + base + di, *vb2 = b.v[2] + base + di;
  S* __restrict o0;
  S* __restrict o1;
  S* __restrict o2;
  S* __restrict n0 = nullptr;
  S* __restrict n1 = nullptr;
  S* __restrict n2 = nullptr;
  if constexpr (kBothEnds) {
    o0 = o.base[0], o1 = o.base[1], o2 = o.base[2];
    n0 = o.far[0], n1 = o.far[1], n2 = o.far[2];
  } else {
    o0 = o.g[0], o1 = o.g[1], o2 = o.g[2];
  }
  for (Index s = 0; s < m; ++s) {
    const S d0 = xb0[s] - xa0[s];
    const S d1 = xb1[s] - xa1[s];
    const S d2 = xb2[s] - xa2[s];
    // The sum in Eigen's order for norm(): the same r as the edge list, so a
    // spring at its rest length exerts exactly 0 in both.
    const S r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    const S inverse = 1 / r;
    S magnitude = k * (r - rest[s]);
    if constexpr (Damped) {
      const S rate = ((vb0[s] - va0[s]) * d0 + (vb1[s] - va1[s]) * d1 + (vb2[s] - va2[s]) * d2) * inverse;
      magnitude += nu * rate;
    }
    const S scale = magnitude * inverse;
    const S g0 = scale * d0, g1 = scale * d1, g2 = scale * d2;
    if constexpr (kBothEnds) {
      o0[s] += g0;
      o1[s] += g1;
      o2[s] += g2;
      n0[s] -= g0;
      n1[s] -= g1;
      n2[s] -= g2;
    } else {
      o0[s] = g0;
      o1[s] = g1;
      o2[s] = g2;
    }
  }
}

// A same-row family's buffered forces onto both ends of its m springs in
// one pass over the row: f[c][first + t] += g[c][t] for the bases, then
// -= g[c][t - di] for the far ends, element by element in that order (the
// bits of one pass for each end).
template <class S>
[[gnu::always_inline]] inline void gather(S (*__restrict f)[kWidth], Index first, Index di, Index m,
                                          const S (*__restrict g)[kTile]) {
  for (int c = 0; c < 3; ++c) {
    S* __restrict out = f[c] + first;
    const S* __restrict gc = g[c];
    const Index bases_only = std::min(di, m);
    for (Index t = 0; t < bases_only; ++t) out[t] += gc[t];
    for (Index t = di; t < m; ++t) out[t] = (out[t] + gc[t]) - gc[t - di];
    for (Index t = std::max(di, m); t < m + di; ++t) out[t] -= gc[t - di];
  }
}

// One vector's lanes from or to p, unaligned. By reference, not by value: a
// 32-byte vector passed by value takes another calling convention with AVX
// than without (GCC's -Wpsabi).
template <class Vector, class S>
[[gnu::always_inline]] inline void load(Vector& v, const S* p) {
  std::memcpy(&v, p, sizeof v);
}
template <class Vector, class S>
[[gnu::always_inline]] inline void store(S* p, const Vector& v) {
  std::memcpy(p, &v, sizeof v);
}
// *p += v.
template <class Vector, class S>
[[gnu::always_inline]] inline void add_to(S* p, const Vector& v) {
  Vector sum;
  load(sum, p);
  sum += v;
  store(p, sum);
}

// The shuffles between Lanes particles' xyz-interleaved values, in three
// vectors a, b, c, and their components x, y, z.
template <class S, int Lanes>
struct Shuffles;

template <class S>
struct Shuffles<S, 2> {
  typedef S Vector __attribute__((vector_size(2 * sizeof(S))));
  // a = x0 y0, b = z0 x1, c = y1 z1.
  [[gnu::always_inline]] static void split(const Vector& a, const Vector& b, const Vector& c, Vector& x, Vector& y,
                                           Vector& z) {
    x = __builtin_shufflevector(a, b, 0, 3);
    y = __builtin_shufflevector(a, c, 1, 2);
    z = __builtin_shufflevector(b, c, 0, 3);
  }
  [[gnu::always_inline]] static void merge(const Vector& x, const Vector& y, const Vector& z, Vector& a, Vector& b,
                                           Vector& c) {
    a = __builtin_shufflevector(x, y, 0, 2);
    b = __builtin_shufflevector(z, x, 0, 3);
    c = __builtin_shufflevector(y, z, 1, 3);
  }
};

template <class S>
struct Shuffles<S, 4> {
  typedef S Vector __attribute__((vector_size(4 * sizeof(S))));
  // a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3; through the pairs
  // xy02 = x0 y0 x2 y2, zx13 = z0 x1 z2 x3, yz13 = y1 z1 y3 z3.
  [[gnu::always_inline]] static void split(const Vector& a, const Vector& b, const Vector& c, Vector& x, Vector& y,
                                           Vector& z) {
    const Vector xy02 = __builtin_shufflevector(a, b, 0, 1, 6, 7);
    const Vector zx13 = __builtin_shufflevector(a, c, 2, 3, 4, 5);
    const Vector yz13 = __builtin_shufflevector(b, c, 0, 1, 6, 7);
    x = __builtin_shufflevector(xy02, zx13, 0, 5, 2, 7);
    y = __builtin_shufflevector(xy02, yz13, 1, 4, 3, 6);
    z = __builtin_shufflevector(zx13, yz13, 0, 5, 2, 7);
  }
  [[gnu::always_inline]] static void merge(const Vector& x, const Vector& y, const Vector& z, Vector& a, Vector& b,
                                           Vector& c) {
    const Vector xy02 = __builtin_shufflevector(x, y, 0, 4, 2, 6);
    const Vector zx13 = __builtin_shufflevector(z, x, 0, 5, 2, 7);
    const Vector yz13 = __builtin_shufflevector(y, z, 1, 5, 3, 7);
    a = __builtin_shufflevector(xy02, zx13, 0, 1, 4, 5);
    b = __builtin_shufflevector(yz13, xy02, 0, 1, 6, 7);
    c = __builtin_shufflevector(zx13, yz13, 2, 3, 6, 7);
  }
};

// Eight floats to an AVX2 register: a = x0 y0 z0 x1 y1 z1 x2 y2,
// b = z2 x3 y3 z3 x4 y4 z4 x5, c = y5 z5 x6 y6 z6 x7 y7 z7; each component
// from a and b first (its first five or six lanes), then the rest from c
// (a lane of the first shuffle not yet filled is taken from lane 0 and
// overwritten by the second).
template <class S>
struct Shuffles<S, 8> {
  typedef S Vector __attribute__((vector_size(8 * sizeof(S))));
  [[gnu::always_inline]] static void split(const Vector& a, const Vector& b, const Vector& c, Vector& x, Vector& y,
                                           Vector& z) {
    const Vector xt = __builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0);
    const Vector yt = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
    const Vector zt = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
    x = __builtin_shufflevector(xt, c, 0, 1, 2, 3, 4, 5, 10, 13);
    y = __builtin_shufflevector(yt, c, 0, 1, 2, 3, 4, 8, 11, 14);
    z = __builtin_shufflevector(zt, c, 0, 1, 2, 3, 4, 9, 12, 15);
  }
  [[gnu::always_inline]] static void merge(const Vector& x, const Vector& y, const Vector& z, Vector& a, Vector& b,
                                           Vector& c) {
    const Vector at = __builtin_shufflevector(x, y, 0, 8, 0, 1, 9, 0, 2, 10);
    const Vector bt = __builtin_shufflevector(x, y, 0, 3, 11, 0, 4, 12, 0, 5);
    const Vector ct = __builtin_shufflevector(x, y, 13, 0, 6, 14, 0, 7, 15, 0);
    a = __builtin_shufflevector(at, z, 0, 1, 8, 3, 4, 9, 6, 7);
    b = __builtin_shufflevector(bt, z, 10, 1, 2, 11, 4, 5, 12, 7);
    c = __builtin_shufflevector(ct, z, 0, 13, 2, 3, 14, 5, 6, 15);
  }
};

// Between the xyz-interleaved state and a tile row's one array per
// component, Lanes particles at a time (then one by one), in GCC/Clang vector
// types that the inlining kernel compiles to SSE2 or AVX2. Left to vectorise
// the plain copy loops, GCC made one pass over the row per component, with
// three loads and four shuffles for every four values; with AVX2 three loads
// and six in-lane or 128-bit shuffles split four particles here. Only moves
// and one addition per value: the same bits as the plain loops.
template <class S, int Lanes>
struct Interleaved {
  using Vector = typename Shuffles<S, Lanes>::Vector;

  // x[i], y[i], z[i] = xyz[3 i], xyz[3 i + 1], xyz[3 i + 2] for i < n.
  [[gnu::always_inline]] static void split(const S* xyz, Index n, S* x, S* y, S* z) {
    Index i = 0;
    for (; i + Lanes <= n; i += Lanes) {
      Vector a, b, c, vx, vy, vz;
      load(a, xyz + 3 * i);
      load(b, xyz + 3 * i + Lanes);
      load(c, xyz + 3 * i + 2 * Lanes);
      Shuffles<S, Lanes>::split(a, b, c, vx, vy, vz);
      store(x + i, vx);
      store(y + i, vy);
      store(z + i, vz);
    }
    for (; i < n; ++i) {
      x[i] = xyz[3 * i];
      y[i] = xyz[3 * i + 1];
      z[i] = xyz[3 * i + 2];
    }
  }

  // xyz[3 i], xyz[3 i + 1], xyz[3 i + 2] += x[i], y[i], z[i] for i < n.
  [[gnu::always_inline]] static void add_merged(const S* x, const S* y, const S* z, Index n, S* xyz) {
    Index i = 0;
    for (; i + Lanes <= n; i += Lanes) {
      Vector vx, vy, vz, a, b, c;
      load(vx, x + i);
      load(vy, y + i);
      load(vz, z + i);
      Shuffles<S, Lanes>::merge(vx, vy, vz, a, b, c);
      add_to(xyz + 3 * i, a);
      add_to(xyz + 3 * i + Lanes, b);
      add_to(xyz + 3 * i + 2 * Lanes, c);
    }
    for (; i < n; ++i) {
      xyz[3 * i] += x[i];
      xyz[3 * i + 1] += y[i];
      xyz[3 * i + 2] += z[i];
    }
  }
};

// One family's springs from one row of a tile.
template <bool Damped, class S>
[[gnu::always_inline]] inline void family_row(TileRow<S>& a, TileRow<S>& b, bool same_row, Index base, Index di,
                                              Index m, const S* rest, S k, S nu, S (*__restrict g)[kTile]) {
  if (same_row) {
    spring_forces<Damped>(a, b, base, di, m, rest, k, nu, Buffer<S>{{g[0], g[1], g[2]}});
    gather<S>(a.f, base, di, m, g);
    return;
  }
  const BothEnds<S> ends{{a.f[0] + base, a.f[1] + base, a.f[2] + base},
                         {b.f[0] + base + di, b.f[1] + base + di, b.f[2] + base + di}};
  spring_forces<Damped>(a, b, base, di, m, rest, k, nu, ends);
}

}  // namespace

GridKernel fastest_grid_kernel() {
#if ODEVAL_GRID_AVX2
  if (__builtin_cpu_supports("avx2")) return GridKernel::avx2;
#endif
  return GridKernel::baseline;
}

template <class S>
BasicGridSprings<S>::BasicGridSprings(Index nx, Index ny, std::vector<Family> families, ConstPoints positions,
                                      GridKernel kernel)
    : nx_(nx), ny_(ny), families_(std::move(families)), kernel_(kernel) {
  if (kernel == GridKernel::avx2 && fastest_grid_kernel() != GridKernel::avx2) {
    throw std::invalid_argument("grid springs: the avx2 kernel was asked for, but this CPU (or build) has no AVX2");
  }
  if (nx < 1 || ny < 1) {
    throw std::invalid_argument("grid springs: expected nx, ny >= 1, got " + std::to_string(nx) + " x " +
                                std::to_string(ny));
  }
  if (nx * ny > positions.cols()) {
    throw std::invalid_argument("grid springs: a " + std::to_string(nx) + " x " + std::to_string(ny) + " grid needs " +
                                std::to_string(nx * ny) + " particles, the system has " +
                                std::to_string(positions.cols()));
  }
  for (std::size_t f = 0; f < families_.size(); ++f) {
    const Family& fam = families_[f];
    check(fam.dj > 0 || (fam.dj == 0 && fam.di > 0), f,
          "offset " + offset_text(fam.di, fam.dj) + ": expected dj > 0, or dj = 0 and di > 0 (each pair once)");
    check(std::abs(fam.di) < nx && fam.dj < ny, f,
          "offset " + offset_text(fam.di, fam.dj) + ": expected |di| < nx = " + std::to_string(nx) +
              " and dj < ny = " + std::to_string(ny) + " (a family with no spring)");
    check(std::isfinite(fam.stiffness) && fam.stiffness >= 0, f,
          "stiffness: expected a finite value >= 0, got " + number_text(fam.stiffness, 17));
    check(std::isfinite(fam.damping) && fam.damping >= 0, f,
          "damping: expected a finite value >= 0, got " + number_text(fam.damping, 17));
    if (fam.rest_length) {
      check(std::isfinite(*fam.rest_length) && *fam.rest_length >= 0, f,
            "rest length: expected a finite value >= 0, got " + number_text(*fam.rest_length, 17));
    }
    damped_ = damped_ || fam.damping != 0;
    halo_ = std::max(halo_, std::abs(fam.di));
    reach_ = std::max(reach_, fam.dj);

    const Span span{std::max<Index>(0, -fam.di), nx - std::abs(fam.di), ny - fam.dj, rest_.size()};
    spans_.push_back(span);
    for (Index j = 0; j < span.rows; ++j) {
      for (Index i = span.first; i < span.first + span.width; ++i) {
        const Index a = j * nx + i;
        const Index b = a + fam.dj * nx + fam.di;
        // As the edge list computes it, (x_b - x_a).norm(): the same bits.
        rest_.push_back(fam.rest_length ? *fam.rest_length : (positions.col(b) - positions.col(a)).norm());
      }
    }
  }
  stencil_ = halo_ <= kHalo && reach_ < kRows;
}

template <class S>
template <class Visit>
void BasicGridSprings<S>::for_each_spring(Visit&& visit) const {
  for (Index j = 0; j < ny_; ++j) {
    for (Index cell = 0; cell < nx_; ++cell) {
      for (std::size_t f = 0; f < families_.size(); ++f) {
        const Family& fam = families_[f];
        const Span& span = spans_[f];
        const Index i = cell + span.first;  // the base whose left end is `cell`
        if (j >= span.rows || i >= span.first + span.width) continue;
        const Index a = j * nx_ + i;
        const std::size_t k = span.offset + static_cast<std::size_t>(j * span.width + cell);
        visit(Spring{a, a + fam.dj * nx_ + fam.di, fam.stiffness, rest_[k], fam.damping});
      }
    }
  }
}

template <class S>
std::vector<BasicSpring<S>> BasicGridSprings<S>::edges() const {
  std::vector<Spring> out;
  out.reserve(rest_.size());
  for_each_spring([&out](const Spring& s) { out.push_back(s); });
  return out;
}

template <class S>
bool BasicGridSprings<S>::append_springs(std::vector<Spring>& out) const {
  for_each_spring([&out](const Spring& s) { out.push_back(s); });
  return true;
}

template <class S>
std::string BasicGridSprings<S>::describe() const {
  return "damped grid springs (" + std::to_string(nx_) + " x " + std::to_string(ny_) + ", " +
         std::to_string(families_.size()) + " families, " + std::to_string(rest_.size()) + " edges)";
}

template <class S>
void BasicGridSprings<S>::accumulate(const ForceInput& in, Points f) const {
  const bool contiguous = in.x.outerStride() == 3 && in.v.outerStride() == 3 && f.outerStride() == 3;
  if (!contiguous || !stencil_) {
    // Not the contiguous 3 x N layout the kernel reads (never the case for a
    // State or a Matrix3X), or a family reaching beyond the tile's ring: the
    // edge list's loop, spring by spring.
    for_each_spring([&](const Spring& s) {
      const typename Shapes<S>::Vec3 fi = detail::spring_force(s, in);
      f.col(s.i) += fi;
      f.col(s.j) -= fi;
    });
    return;
  }
#if ODEVAL_GRID_AVX2
  if (kernel_ == GridKernel::avx2) {
    accumulate_avx2(in.x.data(), in.v.data(), f.data());
    return;
  }
#endif
  accumulate_baseline(in.x.data(), in.v.data(), f.data());
}

// The kernel proper, compiled twice (below) for two instruction sets. Only
// additions, multiplications, divisions and square roots of IEEE scalars,
// lane by lane in the same order and never fused (-mavx2 does not enable
// FMA): both give the same bits.
template <class S>
template <int Lanes>
[[gnu::always_inline]] inline void BasicGridSprings<S>::accumulate_tiles(const S* x, const S* v, S* f) const {
  const Index ring = reach_ + 1;  // rows a base row's springs touch
  TileRow<S> rows[kRows];
  S g[3][kTile];
  for (Index c0 = 0; c0 < nx_; c0 += kTile) {
    const Index c1 = std::min(nx_, c0 + kTile);
    const Index origin = c0 - halo_;  // the grid column of local column 0
    const Index first = std::max<Index>(0, origin);
    const Index last = std::min(nx_, c1 + halo_);
    const Index count = last - first;
    auto load = [&](Index j) {
      TileRow<S>& row = rows[j % ring];
      const Index at = first - origin;
      Interleaved<S, Lanes>::split(x + 3 * (j * nx_ + first), count, row.x[0] + at, row.x[1] + at, row.x[2] + at);
      for (auto& component : row.f) std::fill(component + at, component + at + count, S{0});
      // No family reads them.
      if (damped_)
        Interleaved<S, Lanes>::split(v + 3 * (j * nx_ + first), count, row.v[0] + at, row.v[1] + at, row.v[2] + at);
    };
    auto flush = [&](Index j) {
      const TileRow<S>& row = rows[j % ring];
      const Index at = first - origin;
      Interleaved<S, Lanes>::add_merged(row.f[0] + at, row.f[1] + at, row.f[2] + at, count, f + 3 * (j * nx_ + first));
    };
    for (Index j = 0; j < std::min(ring, ny_); ++j) load(j);
    for (Index j = 0; j < ny_; ++j) {
      for (std::size_t k = 0; k < families_.size(); ++k) {
        const Family& fam = families_[k];
        const Span& span = spans_[k];
        const Index from = std::max(c0, span.first);
        const Index to = std::min(c1, span.first + span.width);
        if (j >= span.rows || from >= to) continue;
        TileRow<S>& a = rows[j % ring];
        TileRow<S>& b = rows[(j + fam.dj) % ring];
        const Index m = to - from;
        const S* rest = rest_.data() + span.offset + static_cast<std::size_t>(j * span.width + from - span.first);
        // An undamped family skips the velocity terms (they would add exactly 0).
        if (fam.damping != 0) {
          family_row<true>(a, b, fam.dj == 0, from - origin, fam.di, m, rest, fam.stiffness, fam.damping, g);
        } else {
          family_row<false>(a, b, fam.dj == 0, from - origin, fam.di, m, rest, fam.stiffness, fam.damping, g);
        }
      }
      // No later row's springs reach row j (dj >= 0): its forces are whole.
      flush(j);
      if (j + ring < ny_) load(j + ring);
    }
  }
}

template <class S>
void BasicGridSprings<S>::accumulate_baseline(const S* x, const S* v, S* f) const {
  accumulate_tiles<kBaselineLanes<S>>(x, v, f);
}

#if ODEVAL_GRID_AVX2
template <class S>
__attribute__((target("avx2"))) void BasicGridSprings<S>::accumulate_avx2(const S* x, const S* v, S* f) const {
  accumulate_tiles<kAvx2Lanes<S>>(x, v, f);
}
#endif

template <class S>
S BasicGridSprings<S>::potential_energy(const ForceInput& in) const {
  S u = 0;
  for_each_spring([&](const Spring& s) { u += detail::spring_potential(s, in); });
  return u;
}

template <class S>
S BasicGridSprings<S>::dissipated_power(const ForceInput& in) const {
  S p = 0;
  for_each_spring([&](const Spring& s) { p += detail::spring_power(s, in); });
  return p;
}

template <class S>
void BasicGridSprings<S>::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  for_each_spring([&](const Spring& s) { detail::add_spring_jacobian(s, in, sink); });
}

template class BasicGridSprings<float>;
template class BasicGridSprings<double>;

}  // namespace odeval

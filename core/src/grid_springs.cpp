#include <odeval/core/forces/grid_springs.hpp>

#include "spring_terms.hpp"
#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace odeval {

namespace {

// Springs per pass of the row kernel within a row (dj = 0): their forces
// wait in a buffer on the stack (3 KiB) between the loop that computes them
// and the two that add them to the ends. One pass over a row would alias: in
// a (1, 0) family the spring at i writes particle i + 1, which the spring at
// i + 1 writes too, and that dependence keeps the compiler from vectorising a
// fused loop.
constexpr Index kChunk = 128;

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

// Spring s of a strip: base at xa + 3 s, far end at xb + 3 s (likewise v),
// rest length rest[s]. The formula of SpringNetwork::accumulate with 1 / r
// taken once (one division instead of three or four): the same figures to
// rounding. Returns the force on the base as scale * d.
struct StripSpring {
  Real d0, d1, d2, scale;
};
template <bool Damped>
inline StripSpring strip_spring(const Real* xa, const Real* xb, const Real* va, const Real* vb, const Real* rest,
                                Real k, Real nu, Index s) {
  const Real d0 = xb[3 * s] - xa[3 * s];
  const Real d1 = xb[3 * s + 1] - xa[3 * s + 1];
  const Real d2 = xb[3 * s + 2] - xa[3 * s + 2];
  // The sum in Eigen's order for norm(): the same r as the edge list, so a
  // spring at its rest length exerts exactly 0 in both.
  const Real r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
  const Real inverse = 1 / r;
  Real magnitude = k * (r - rest[s]);
  if constexpr (Damped) {
    const Real rate =
        ((vb[3 * s] - va[3 * s]) * d0 + (vb[3 * s + 1] - va[3 * s + 1]) * d1 + (vb[3 * s + 2] - va[3 * s + 2]) * d2) *
        inverse;
    magnitude += nu * rate;
  }
  return {d0, d1, d2, magnitude * inverse};
}

// g[3 s + c] = the force on the base of spring s, for s < m.
template <bool Damped>
void spring_forces(const Real* xa, const Real* xb, const Real* va, const Real* vb, const Real* rest, Real k, Real nu,
                   Index m, Real* g) {
  for (Index s = 0; s < m; ++s) {
    const StripSpring t = strip_spring<Damped>(xa, xb, va, vb, rest, k, nu, s);
    g[3 * s] = t.scale * t.d0;
    g[3 * s + 1] = t.scale * t.d1;
    g[3 * s + 2] = t.scale * t.d2;
  }
}

// The same springs with their forces added straight to the ends: fa[3 s + c]
// += g, fb[3 s + c] -= g. Only where the two ranges of m particles are
// disjoint, which `__restrict` tells the compiler (it cannot prove it, and
// would not vectorise otherwise), and where f does not overlap x or v (a
// force adds into its own buffer). Saves the buffer's store and two reloads.
template <bool Damped>
void add_spring_forces(const Real* xa, const Real* xb, const Real* va, const Real* vb, const Real* rest, Real k,
                       Real nu, Index m, Real* __restrict fa, Real* __restrict fb) {
  for (Index s = 0; s < m; ++s) {
    const StripSpring t = strip_spring<Damped>(xa, xb, va, vb, rest, k, nu, s);
    fa[3 * s] += t.scale * t.d0;
    fa[3 * s + 1] += t.scale * t.d1;
    fa[3 * s + 2] += t.scale * t.d2;
    fb[3 * s] -= t.scale * t.d0;
    fb[3 * s + 1] -= t.scale * t.d1;
    fb[3 * s + 2] -= t.scale * t.d2;
  }
}

}  // namespace

GridSprings::GridSprings(Index nx, Index ny, std::vector<GridSpringFamily> families, ConstPoints positions)
    : nx_(nx), ny_(ny), families_(std::move(families)) {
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
    const GridSpringFamily& fam = families_[f];
    check(fam.dj > 0 || (fam.dj == 0 && fam.di > 0), f,
          "offset " + offset_text(fam.di, fam.dj) + ": expected dj > 0, or dj = 0 and di > 0 (each pair once)");
    check(std::abs(fam.di) < nx && fam.dj < ny, f,
          "offset " + offset_text(fam.di, fam.dj) + ": expected |di| < nx = " + std::to_string(nx) +
              " and dj < ny = " + std::to_string(ny) + " (a family with no spring)");
    check(std::isfinite(fam.stiffness) && fam.stiffness >= 0, f,
          "stiffness: expected a finite value >= 0, got " + detail::number(fam.stiffness));
    check(std::isfinite(fam.damping) && fam.damping >= 0, f,
          "damping: expected a finite value >= 0, got " + detail::number(fam.damping));
    if (fam.rest_length) {
      check(std::isfinite(*fam.rest_length) && *fam.rest_length >= 0, f,
            "rest length: expected a finite value >= 0, got " + detail::number(*fam.rest_length));
    }
    damped_ = damped_ || fam.damping != 0;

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
}

template <class Visit>
void GridSprings::for_each_spring(Visit&& visit) const {
  for (Index j = 0; j < ny_; ++j) {
    for (Index cell = 0; cell < nx_; ++cell) {
      for (std::size_t f = 0; f < families_.size(); ++f) {
        const GridSpringFamily& fam = families_[f];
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

std::vector<Spring> GridSprings::edges() const {
  std::vector<Spring> out;
  out.reserve(rest_.size());
  for_each_spring([&out](const Spring& s) { out.push_back(s); });
  return out;
}

std::string GridSprings::describe() const {
  return "damped grid springs (" + std::to_string(nx_) + " x " + std::to_string(ny_) + ", " +
         std::to_string(families_.size()) + " families, " + std::to_string(rest_.size()) + " edges)";
}

template <bool Damped>
void GridSprings::accumulate_row(std::size_t family, Index j, const Real* x, const Real* v, Real* f) const {
  const GridSpringFamily& fam = families_[family];
  const Span& span = spans_[family];
  const Index far = fam.dj * nx_ + fam.di;  // b - a
  if (fam.dj > 0) {
    // The far ends are a row or more ahead: b - a = dj nx + di >= nx - |di|
    // = width, so the bases [a, a + width) and the far ends never overlap.
    const Index a = j * nx_ + span.first;
    add_spring_forces<Damped>(x + 3 * a, x + 3 * (a + far), v + 3 * a, v + 3 * (a + far),
                              rest_.data() + span.offset + static_cast<std::size_t>(j * span.width), fam.stiffness,
                              fam.damping, span.width, f + 3 * a, f + 3 * (a + far));
    return;
  }
  Real g[3 * kChunk];
  for (Index start = 0; start < span.width; start += kChunk) {
    const Index m = std::min(kChunk, span.width - start);
    const Index a = j * nx_ + span.first + start;
    const Real* rest = rest_.data() + span.offset + static_cast<std::size_t>(j * span.width + start);
    spring_forces<Damped>(x + 3 * a, x + 3 * (a + far), v + 3 * a, v + 3 * (a + far), rest, fam.stiffness, fam.damping,
                          m, g);
    Real* fa = f + 3 * a;
    for (Index c = 0; c < 3 * m; ++c) fa[c] += g[c];
    Real* fb = f + 3 * (a + far);
    for (Index c = 0; c < 3 * m; ++c) fb[c] -= g[c];
  }
}

void GridSprings::accumulate(const ForceInput& in, Points f) const {
  if (in.x.outerStride() != 3 || in.v.outerStride() != 3 || f.outerStride() != 3) {
    // Not the contiguous 3 x N layout the kernel reads (never the case for a
    // State or a Matrix3X): the edge list's loop, spring by spring.
    for_each_spring([&](const Spring& s) {
      const Vec3 fi = detail::spring_force(s, in);
      f.col(s.i) += fi;
      f.col(s.j) -= fi;
    });
    return;
  }
  // Row by row, every family's springs from that row: the rows a family
  // reaches (j to j + dj) are still in cache for the next family. An
  // undamped family skips the velocity loads (the damping term would add
  // exactly 0).
  for (Index j = 0; j < ny_; ++j) {
    for (std::size_t k = 0; k < families_.size(); ++k) {
      if (j >= spans_[k].rows) continue;
      if (families_[k].damping != 0) {
        accumulate_row<true>(k, j, in.x.data(), in.v.data(), f.data());
      } else {
        accumulate_row<false>(k, j, in.x.data(), in.v.data(), f.data());
      }
    }
  }
}

Real GridSprings::potential_energy(const ForceInput& in) const {
  Real u = 0;
  for_each_spring([&](const Spring& s) { u += detail::spring_potential(s, in); });
  return u;
}

Real GridSprings::dissipated_power(const ForceInput& in) const {
  Real p = 0;
  for_each_spring([&](const Spring& s) { p += detail::spring_power(s, in); });
  return p;
}

void GridSprings::add_jacobian(const ForceInput& in, JacobianSink& sink) const {
  for_each_spring([&](const Spring& s) { detail::add_spring_jacobian(s, in, sink); });
}

}  // namespace odeval

#pragma once
// Damped springs on a structured nx x ny grid: particle j nx + i sits at
// column i, row j (the first nx ny particles of the system). A family with
// offset (di, dj) joins every (i, j) to (i + di, j + dj) where both exist,
// with one stiffness k and damping nu; e.g. a cloth's structural (1, 0) and
// (0, 1), shear (1, 1) and (-1, 1), bending (2, 0) and (0, 2). Each spring
// follows the force law of springs.hpp (SpringNetwork), with i the base
// (i, j) and j the far end:
//   f_i = (k (r - l) + nu ((v_j - v_i) . u)) u,   f_j = -f_i.
//
// Why a second spring force: accumulate is a stencil kernel. It copies the
// grid, in tiles of 128 columns and a ring of rows, out of the xyz-interleaved
// state into one array per component and walks each family's springs there
// with contiguous loads and stores only, no index list and no scattered
// writes, so the compiler vectorises it (two springs per instruction with
// SSE2, four with AVX2, chosen at run time: GridKernel). On the cloth the
// spring force is about 2.7 to 2.9 times faster than SpringNetwork's edge
// loop with AVX2 and 1.4 to 1.5 times with SSE2 (docs/performance.md).
// Families reaching more than 8 columns or 3 rows from their base take the
// edge list's loop instead (stencil()).
// It sums each particle's springs in another order than the edge loop, so
// the two agree to rounding (1e-13 of the force), not bit for bit. The
// cold paths (energy, dissipated power, Jacobian) visit the springs in the
// order of edges() with SpringNetwork's per-spring code, so they equal
// those of SpringNetwork(edges()) exactly.

#include <odeval/core/force.hpp>
#include <odeval/core/forces/springs.hpp>

#include <optional>
#include <vector>

// The instruction set of GridSprings' AVX2 kernel, where it is built.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ODEVAL_AVX2_TARGET __attribute__((target("avx2")))
#else
#define ODEVAL_AVX2_TARGET
#endif

namespace odeval {

template <class S>
struct BasicGridSpringFamily {
  Index di;  // column offset, any sign
  Index dj;  // row offset >= 0; (di, 0) needs di > 0, so each pair is one spring once
  S stiffness;
  S damping = 0;
  // None: every spring's own length in the positions given to the
  // constructor (what an edge list built from the initial positions holds;
  // on a grid of rounded coordinates these differ in the last bits).
  std::optional<S> rest_length = std::nullopt;
};

// The instruction set the stencil kernel runs on: baseline x86-64 (SSE2) or
// AVX2, whichever the CPU has (fastest_grid_kernel); chosen at run time, so
// one build serves both. They give the same bits (tested), so trajectories do
// not depend on the machine's vector width.
enum class GridKernel { baseline, avx2 };
[[nodiscard]] GridKernel fastest_grid_kernel();

// In float and double (the vector kernel works on either: twice the lanes in
// float); a long double system takes the edge list (scalar_cast.hpp).
template <class S>
class BasicGridSprings final : public BasicForce<S> {
 public:
  using typename BasicForce<S>::ForceInput;
  using typename BasicForce<S>::JacobianSink;
  using typename BasicForce<S>::Points;
  using Family = BasicGridSpringFamily<S>;
  using Spring = BasicSpring<S>;
  using ConstPoints = typename Shapes<S>::ConstPoints;

  // Throws std::invalid_argument naming the family on nx or ny < 1, a grid of
  // more particles than `positions` has columns, an offset outside the grid
  // or not in the canonical direction above, a negative or non-finite k, nu
  // or rest length, and on the avx2 kernel where the CPU lacks AVX2.
  BasicGridSprings(Index nx, Index ny, std::vector<Family> families, ConstPoints positions,
                   GridKernel kernel = fastest_grid_kernel());

  // The same springs in scalar S, every stiffness, damping and rest length
  // rounded from `other`'s.
  template <class U>
  BasicGridSprings(const BasicGridSprings<U>& other, GridKernel kernel);

  [[nodiscard]] Index nx() const { return nx_; }
  [[nodiscard]] Index ny() const { return ny_; }
  [[nodiscard]] const std::vector<Family>& families() const { return families_; }
  [[nodiscard]] Index spring_count() const { return static_cast<Index>(rest_.size()); }
  [[nodiscard]] GridKernel kernel() const { return kernel_; }
  // Whether accumulate runs the stencil kernel: every family within 8
  // columns and 3 rows of its base (the cloth's reach 2). Otherwise it runs
  // the edge list's loop over edges().
  [[nodiscard]] bool stencil() const { return stencil_; }

  // The same springs as an edge list, cell by cell (row j, then column),
  // each cell's springs in family order; a family with di < 0 is listed at
  // the cell of its left end, (i + di, j). For the built-in cloth this is
  // the order its SpringNetwork had.
  [[nodiscard]] std::vector<Spring> edges() const;

  [[nodiscard]] std::string describe() const override;
  void accumulate(const ForceInput& in, Points f) const override;
  [[nodiscard]] S potential_energy(const ForceInput& in) const override;
  [[nodiscard]] S dissipated_power(const ForceInput& in) const override;
  [[nodiscard]] bool velocity_dependent() const override { return damped_; }
  // The springs of edges(), in its order, without building a new list.
  bool append_springs(std::vector<Spring>& out) const override;
  void add_jacobian(const ForceInput& in, JacobianSink& sink) const override;
  [[nodiscard]] Index jacobian_blocks(Index /*particles*/) const override { return 4 * spring_count(); }

 private:
  template <class U>
  friend class BasicGridSprings;

  // Where a family's springs are: bases (i, j) for i in [first, first +
  // width), j in [0, rows); rest lengths at rest_[offset + j width + i - first].
  struct Span {
    Index first;
    Index width;
    Index rows;
    std::size_t offset;
  };

  // Calls visit(spring) for every spring in the order of edges().
  template <class Visit>
  void for_each_spring(Visit&& visit) const;
  // The stencil kernel (grid_springs.cpp), Lanes scalars to a vector, and
  // its two instruction sets.
  template <int Lanes>
  void accumulate_tiles(const S* x, const S* v, S* f) const;
  void accumulate_baseline(const S* x, const S* v, S* f) const;
  // Defined and called on x86-64 only. The target attribute is on the
  // declaration: on the out-of-class definition of a class template's member
  // GCC ignores it, and the kernel would be compiled for the baseline.
  ODEVAL_AVX2_TARGET void accumulate_avx2(const S* x, const S* v, S* f) const;

  Index nx_;
  Index ny_;
  std::vector<Family> families_;
  std::vector<Span> spans_;
  std::vector<S> rest_;
  bool damped_ = false;
  Index halo_ = 0;   // the largest |di|
  Index reach_ = 0;  // the largest dj
  bool stencil_ = false;
  GridKernel kernel_;
};

template <class S>
template <class U>
BasicGridSprings<S>::BasicGridSprings(const BasicGridSprings<U>& other, GridKernel kernel)
    : nx_(other.nx_),
      ny_(other.ny_),
      spans_(),
      rest_(other.rest_.begin(), other.rest_.end()),
      damped_(other.damped_),
      halo_(other.halo_),
      reach_(other.reach_),
      stencil_(other.stencil_),
      kernel_(kernel) {
  for (const auto& f : other.families_) {
    families_.push_back(
        {f.di, f.dj, S(f.stiffness), S(f.damping), f.rest_length ? std::optional<S>(S(*f.rest_length)) : std::nullopt});
  }
  for (const auto& span : other.spans_) spans_.push_back({span.first, span.width, span.rows, span.offset});
}

extern template class BasicGridSprings<float>;
extern template class BasicGridSprings<double>;

using GridSpringFamily = BasicGridSpringFamily<Real>;
using GridSprings = BasicGridSprings<Real>;

}  // namespace odeval

// GridSprings (the stencil kernel) against SpringNetwork on the same springs,
// its edges(): the force to rounding (another order of summation), the
// energy, dissipated power and Jacobian exactly (the same per-spring code in
// the same order), on deformed, moving grids.
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/scalar_cast.hpp>
#include <odeval/core/state.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace odeval {
namespace {

// The bar: rounding of a few springs' sums at each particle.
constexpr Real kAgreement = 1e-13;

// An nx x ny grid of spacing h in the x-z plane (coordinates rounded as the
// cloth's are, so rest lengths from them differ in the last bits).
Matrix3X grid_positions(Index nx, Index ny, Real h) {
  Matrix3X x(3, nx * ny);
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) x.col(j * nx + i) = Vec3(h * static_cast<Real>(i), 0, h * static_cast<Real>(j));
  }
  return x;
}

// Every cloth family with its own stiffness and damping; `damping` scales
// them (0: undamped). The shear (1, 1) family takes an explicit rest length.
std::vector<GridSpringFamily> cloth_families(Real damping, Real h) {
  return {
      {1, 0, 50, 0.02 * damping, std::nullopt},  {0, 1, 40, 0.03 * damping, std::nullopt},
      {1, 1, 30, 0.01 * damping, 1.5 * h},       {-1, 1, 35, 0.04 * damping, std::nullopt},
      {2, 0, 10, 0.005 * damping, std::nullopt}, {0, 2, 12, 0.0, std::nullopt},
  };
}

// The grid moved off its rest state: every spring stretched or compressed
// by up to 30 % of the spacing, in all three directions, and moving.
State deformed(const Matrix3X& rest, Real h, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1, 1);
  State s(rest.cols());
  for (Index p = 0; p < rest.cols(); ++p) {
    s.x().col(p) = rest.col(p) + 0.3 * h * Vec3(u(rng), u(rng), u(rng));
    s.v().col(p) = Vec3(u(rng), u(rng), u(rng));
  }
  return s;
}

Matrix3X force_of(const Force& force, const State& s, const VectorX& m) {
  Matrix3X f = Matrix3X::Zero(3, s.size());
  force.accumulate({0, s.x(), s.v(), m}, f);
  return f;
}

Real relative_difference(const Matrix3X& a, const Matrix3X& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

struct Block {
  Index row;
  Index col;
  Mat3 dfdx;
  Mat3 dfdv;
  bool operator==(const Block&) const = default;
};

// Records every block in the order it arrives.
class RecordingSink final : public JacobianSink {
 public:
  explicit RecordingSink(bool definite) : definite_(definite) {}
  void add_position_block(Index r, Index c, const Mat3& b) override { blocks.push_back({r, c, b, Mat3::Zero()}); }
  void add_velocity_block(Index r, Index c, const Mat3& b) override { blocks.push_back({r, c, Mat3::Zero(), b}); }
  void add_blocks(Index r, Index c, const Mat3& dx, const Mat3& dv) override { blocks.push_back({r, c, dx, dv}); }
  [[nodiscard]] bool definite_part() const override { return definite_; }
  std::vector<Block> blocks;

 private:
  bool definite_;
};

// (nx, ny, damping scale): square and oblong grids, two wider than the
// kernel's tile of 128 columns (tiles and their halos meet; 300 x 7 also
// cycles the ring of rows), damped and undamped.
class GridAgainstEdgeList : public testing::TestWithParam<std::tuple<Index, Index, Real>> {};

TEST_P(GridAgainstEdgeList, ForcesAgreeToRoundingAndColdPathsExactly) {
  const auto [nx, ny, damping] = GetParam();
  const Real h = 1 / static_cast<Real>(nx - 1);
  const Matrix3X rest = grid_positions(nx, ny, h);
  const GridSprings grid(nx, ny, cloth_families(damping, h), rest);
  const SpringNetwork edges(grid.edges(), nx * ny);
  EXPECT_EQ(grid.velocity_dependent(), edges.velocity_dependent());
  EXPECT_EQ(grid.jacobian_blocks(nx * ny), edges.jacobian_blocks(nx * ny));
  const VectorX m = VectorX::Constant(nx * ny, 0.01);

  for (const unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const State s = deformed(rest, h, seed);
    const ForceInput in{0, s.x(), s.v(), m};
    const Matrix3X f_edges = force_of(edges, s, m);
    EXPECT_LE(relative_difference(force_of(grid, s, m), f_edges), kAgreement);
    // The net force of internal springs is zero (to rounding).
    EXPECT_LE(force_of(grid, s, m).rowwise().sum().cwiseAbs().maxCoeff(), 1e-12 * f_edges.cwiseAbs().maxCoeff() * nx);

    EXPECT_EQ(grid.potential_energy(in), edges.potential_energy(in));
    EXPECT_EQ(grid.dissipated_power(in), edges.dissipated_power(in));
    for (const bool definite : {false, true}) {
      RecordingSink a(definite), b(definite);
      grid.add_jacobian(in, a);
      edges.add_jacobian(in, b);
      EXPECT_TRUE(a.blocks == b.blocks) << "definite part: " << definite;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grids, GridAgainstEdgeList,
    testing::Values(std::make_tuple(Index{6}, Index{6}, Real{1}), std::make_tuple(Index{9}, Index{4}, Real{1}),
                    std::make_tuple(Index{300}, Index{3}, Real{1}), std::make_tuple(Index{300}, Index{7}, Real{1}),
                    std::make_tuple(Index{129}, Index{5}, Real{0}), std::make_tuple(Index{7}, Index{5}, Real{0})));

TEST(GridSprings, AtRestLengthsExertExactlyNothing) {
  const Index n = 17;
  const Real h = 1 / static_cast<Real>(n - 1);
  const Matrix3X rest = grid_positions(n, n, h);
  std::vector<GridSpringFamily> families = cloth_families(1, h);
  families[2].rest_length.reset();  // every rest length from the positions
  const GridSprings grid(n, n, families, rest);
  State s(n * n);
  s.x() = rest;
  const VectorX m = VectorX::Constant(n * n, 1);
  // r is computed as the edge list computes it, so r - l is exactly 0.
  EXPECT_EQ(force_of(grid, s, m).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(grid.potential_energy({0, s.x(), s.v(), m}), 0);
}

TEST(GridSprings, EdgesAreListedCellByCellInFamilyOrder) {
  const Matrix3X x = grid_positions(3, 2, 1);
  const GridSprings grid(3, 2, {{1, 0, 1, 0, std::nullopt}, {-1, 1, 2, 0, std::nullopt}, {0, 1, 3, 0, 7.0}}, x);
  // Particle j nx + i. Cell (0, 0): (0,1) then the (-1, 1) spring from (1, 0)
  // to (0, 1), then (0, 3); cell (1, 0): (1, 2), (2, 4), (1, 4); cell (2, 0):
  // (2, 5); row 1: (3, 4), (4, 5).
  const std::vector<std::tuple<Index, Index, Real>> expected = {{0, 1, 1}, {1, 3, 2}, {0, 3, 3}, {1, 2, 1}, {2, 4, 2},
                                                                {1, 4, 3}, {2, 5, 3}, {3, 4, 1}, {4, 5, 1}};
  const std::vector<Spring> edges = grid.edges();
  ASSERT_EQ(edges.size(), expected.size());
  ASSERT_EQ(grid.spring_count(), static_cast<Index>(expected.size()));
  for (std::size_t k = 0; k < edges.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(edges[k].i, std::get<0>(expected[k]));
    EXPECT_EQ(edges[k].j, std::get<1>(expected[k]));
    EXPECT_EQ(edges[k].stiffness, std::get<2>(expected[k]));
    EXPECT_EQ(edges[k].rest_length, edges[k].stiffness == 3 ? 7.0 : (x.col(edges[k].j) - x.col(edges[k].i)).norm());
  }
}

// A view with an outer stride other than 3 takes the spring-by-spring path:
// the same figures.
TEST(GridSprings, StridedViewsGiveTheSameForce) {
  const Index n = 5;
  const Matrix3X rest = grid_positions(n, n, 0.25);
  const GridSprings grid(n, n, cloth_families(1, 0.25), rest);
  const State s = deformed(rest, 0.25, 9);
  const VectorX m = VectorX::Constant(n * n, 1);
  Eigen::Matrix<Real, 6, Eigen::Dynamic> xv(6, n * n);
  xv.topRows<3>() = s.x();
  xv.bottomRows<3>() = s.v();
  Eigen::Matrix<Real, 6, Eigen::Dynamic> f = Eigen::Matrix<Real, 6, Eigen::Dynamic>::Zero(6, n * n);
  Points f_view = f.topRows<3>();
  ASSERT_NE(f_view.outerStride(), 3);
  grid.accumulate({0, xv.topRows<3>(), xv.bottomRows<3>(), m}, f_view);
  EXPECT_LE(relative_difference(f.topRows<3>(), force_of(grid, s, m)), kAgreement);
}

// The two instruction sets of the kernel: the same bits, so a trajectory
// (and a scene's re-import) does not depend on the machine it runs on.
TEST(GridSprings, BaselineAndAvx2KernelsGiveTheSameBits) {
  if (fastest_grid_kernel() != GridKernel::avx2) GTEST_SKIP() << "this CPU has no AVX2";
  for (const auto& [nx, ny] : {std::pair<Index, Index>{37, 23}, std::pair<Index, Index>{301, 6}}) {
    SCOPED_TRACE(nx);
    const Real h = 1 / static_cast<Real>(nx - 1);
    const Matrix3X rest = grid_positions(nx, ny, h);
    const GridSprings avx2(nx, ny, cloth_families(1, h), rest, GridKernel::avx2);
    const GridSprings baseline(nx, ny, cloth_families(1, h), rest, GridKernel::baseline);
    EXPECT_EQ(avx2.kernel(), GridKernel::avx2);
    EXPECT_EQ(baseline.kernel(), GridKernel::baseline);
    ASSERT_TRUE(avx2.stencil());
    const State s = deformed(rest, h, 4);
    const VectorX m = VectorX::Constant(nx * ny, 0.01);
    const Matrix3X fa = force_of(avx2, s, m);
    const Matrix3X fb = force_of(baseline, s, m);
    EXPECT_TRUE(fa == fb) << "largest difference " << (fa - fb).cwiseAbs().maxCoeff();
  }
}

// Rows of every width from 3 to 13 particles: the kernel copies a row in and
// out of its tiles 2 (SSE2) or 4 (AVX2) particles at a time, then one by one,
// so these cover every remainder of both. It adds onto the force it is given.
TEST(GridSprings, EveryRowWidthAgreesAndAddsOntoTheGivenForce) {
  std::vector<GridKernel> kernels = {GridKernel::baseline};
  if (fastest_grid_kernel() == GridKernel::avx2) kernels.push_back(GridKernel::avx2);
  for (Index nx = 3; nx <= 13; ++nx) {
    SCOPED_TRACE(nx);
    const Index ny = 3;
    const Real h = 1 / static_cast<Real>(nx - 1);
    const Matrix3X rest = grid_positions(nx, ny, h);
    const SpringNetwork edges(GridSprings(nx, ny, cloth_families(1, h), rest).edges(), nx * ny);
    const State s = deformed(rest, h, 5);
    const VectorX m = VectorX::Constant(nx * ny, 0.01);
    const Matrix3X f_edges = force_of(edges, s, m);
    const Matrix3X given = 3 * s.v();
    for (const GridKernel kernel : kernels) {
      const GridSprings grid(nx, ny, cloth_families(1, h), rest, kernel);
      ASSERT_TRUE(grid.stencil());
      const Matrix3X alone = force_of(grid, s, m);
      EXPECT_LE(relative_difference(alone, f_edges), kAgreement);
      Matrix3X f = given;
      grid.accumulate({0, s.x(), s.v(), m}, f);
      const Matrix3X expected = given + alone;
      EXPECT_TRUE(f == expected) << "largest difference " << (f - expected).cwiseAbs().maxCoeff();
    }
  }
}

// Families that reach beyond the tile's halo (8 columns) or ring (3 rows on)
// take the edge list's loop: then the force is the edge list's bit for bit.
// Within those reaches, the stencil kernel.
TEST(GridSprings, FamiliesBeyondTheStencilsReachTakeTheEdgeLoop) {
  const Index nx = 20, ny = 9;
  const Matrix3X rest = grid_positions(nx, ny, 0.1);
  const State s = deformed(rest, 0.1, 5);
  const VectorX m = VectorX::Constant(nx * ny, 0.01);
  const std::vector<std::vector<GridSpringFamily>> beyond = {{{1, 0, 5, 0.1}, {9, 0, 3, 0.2}},
                                                             {{0, 1, 5, 0.1}, {-2, 4, 3, 0.2}}};
  for (const auto& families : beyond) {
    const GridSprings grid(nx, ny, families, rest);
    EXPECT_FALSE(grid.stencil());
    const SpringNetwork edges(grid.edges(), nx * ny);
    EXPECT_TRUE(force_of(grid, s, m) == force_of(edges, s, m));
  }
  const GridSprings within(nx, ny, {{8, 0, 5, 0.1}, {-8, 3, 3, 0.2}, {1, 1, 2, 0}}, rest);
  EXPECT_TRUE(within.stencil());
  EXPECT_LE(relative_difference(force_of(within, s, m), force_of(SpringNetwork(within.edges(), nx * ny), s, m)),
            kAgreement);
}

TEST(GridSprings, RejectsBadGridsAndFamilies) {
  const Matrix3X x = grid_positions(4, 3, 1);
  const auto message = [&](Index nx, Index ny, GridSpringFamily f) -> std::string {
    try {
      const GridSprings grid(nx, ny, {f}, x);
      return "accepted";
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
  };
  const auto has = [](const std::string& what, const std::string& part) {
    return what.find(part) != std::string::npos;
  };
  EXPECT_PRED2(has, message(0, 3, {1, 0, 1}), "expected nx, ny >= 1, got 0 x 3");
  EXPECT_PRED2(has, message(4, 4, {1, 0, 1}), "a 4 x 4 grid needs 16 particles, the system has 12");
  EXPECT_PRED2(has, message(4, 3, {0, 0, 1}), "family 0: offset (0, 0): expected dj > 0, or dj = 0 and di > 0");
  EXPECT_PRED2(has, message(4, 3, {-1, 0, 1}), "offset (-1, 0): expected dj > 0");
  EXPECT_PRED2(has, message(4, 3, {1, -1, 1}), "offset (1, -1): expected dj > 0");
  EXPECT_PRED2(has, message(4, 3, {4, 0, 1}), "offset (4, 0): expected |di| < nx = 4 and dj < ny = 3");
  EXPECT_PRED2(has, message(4, 3, {0, 3, 1}), "offset (0, 3): expected |di| < nx = 4 and dj < ny = 3");
  EXPECT_PRED2(has, message(4, 3, {1, 0, -1}), "stiffness: expected a finite value >= 0, got -1");
  EXPECT_PRED2(has, message(4, 3, {1, 0, 1, NAN}), "damping: expected a finite value >= 0, got nan");
  EXPECT_PRED2(has, message(4, 3, {1, 0, 1, 0, -2.0}), "rest length: expected a finite value >= 0, got -2");
  EXPECT_EQ(message(4, 3, {-3, 2, 1}), "accepted");
}

// --- the kernel in float: four lanes with SSE2, eight with AVX2 ---

using FloatPoints = Shapes<float>::Matrix3X;

FloatPoints float_force_of(const BasicForce<float>& force, const State& s, const VectorX& m) {
  const BasicState<float> sf = scalar_cast<float>(s);
  const Shapes<float>::VectorX mf = m.cast<float>();
  FloatPoints f = FloatPoints::Zero(3, s.size());
  force.accumulate({0, sf.x(), sf.v(), mf}, f);
  return f;
}

// Rows of 3 to 21 particles cover every tail of 4 and 8 lanes. Against the
// float edge list of the same springs: agreement to float's rounding (1e-5
// of the largest force, eps_f = 6e-8 times a handful of terms, with margin),
// and on both instruction sets the same bits.
TEST(GridSprings, InFloatEveryRowWidthAgreesWithTheEdgeListAndBothKernelsGiveTheSameBits) {
  const bool avx2 = fastest_grid_kernel() == GridKernel::avx2;
  for (Index nx = 3; nx <= 21; ++nx) {
    SCOPED_TRACE(nx);
    const Index ny = 4;
    const Real h = 1 / static_cast<Real>(nx - 1);
    const Matrix3X rest = grid_positions(nx, ny, h);
    const GridSprings grid(nx, ny, cloth_families(0.5, h), rest);
    const BasicGridSprings<float> baseline(grid, GridKernel::baseline);
    ASSERT_TRUE(baseline.stencil());
    std::vector<BasicSpring<float>> edges;
    for (const Spring& e : grid.edges())
      edges.push_back({e.i, e.j, float(e.stiffness), float(e.rest_length), float(e.damping)});
    const BasicSpringNetwork<float> network(edges, nx * ny);
    const State s = deformed(rest, h, 9);
    const VectorX m = VectorX::Constant(nx * ny, 0.01);
    const FloatPoints fb = float_force_of(baseline, s, m);
    const FloatPoints fe = float_force_of(network, s, m);
    EXPECT_LE((fb - fe).cwiseAbs().maxCoeff(), 1e-5f * fe.cwiseAbs().maxCoeff());
    // And the float force is the double one to float's rounding.
    EXPECT_LE(relative_difference(fb.cast<Real>(), force_of(grid, s, m)), 1e-5);
    if (avx2) {
      const FloatPoints fa = float_force_of(BasicGridSprings<float>(grid, GridKernel::avx2), s, m);
      EXPECT_TRUE(fa == fb) << "largest difference " << (fa - fb).cwiseAbs().maxCoeff();
    }
  }
}

}  // namespace
}  // namespace odeval

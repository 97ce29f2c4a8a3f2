// The "grid-springs" force of a scene (docs/scene-format.md): a GridSprings
// written as its grid and families, so that a structured cloth keeps its
// stencil kernel through an export and re-import, and rest lengths that
// default to the initial distances are recomputed from the same positions
// by the same code, bit for bit.
#include <odeval/core/forces/grid_springs.hpp>

#include "scene_parts.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace odeval::detail {

using json_input::Node;

namespace {

using nlohmann::ordered_json;

// nx or ny: at least one column (row), at most the particles there are.
Index grid_size(const Node& node, Index particles) {
  const std::string expected = "an integer in [1, " + std::to_string(particles) + "] (at most the particle count)";
  if (!node.value().is_number_integer()) node.fail_expected(expected);
  const long long n = node.integer();
  if (n < 1 || n > particles) node.fail_expected(expected);
  return static_cast<Index>(n);
}

GridSpringFamily read_family(const Node& node, Index nx, Index ny) {
  node.expect_object({"offset", "k", "nu", "rest_length"});
  const Node offset = node.at("offset");
  const auto& o = offset.value();
  if (!o.is_array() || o.size() != 2 || !o[0].is_number_integer() || !o[1].is_number_integer()) {
    offset.fail_expected("an array of 2 integers [di, dj]");
  }
  const Index di = offset[0].integer();
  const Index dj = offset[1].integer();
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + a
  // temporary string.
  std::string text = "[";
  text += std::to_string(di);
  text += ", ";
  text += std::to_string(dj);
  text += "]";
  if (!(dj > 0 || (dj == 0 && di > 0))) {
    offset.fail("offset " + text + ": expected dj > 0, or dj = 0 and di > 0 (each pair of particles once)");
  }
  // Not |di| >= nx: |di| overflows for di = -2^63.
  if (di <= -nx || di >= nx || dj >= ny) {
    offset.fail("offset " + text + ": expected |di| < nx = " + std::to_string(nx) +
                " and dj < ny = " + std::to_string(ny) + " (a family without a spring)");
  }
  GridSpringFamily family{di, dj, node.at("k").non_negative(), 0, std::nullopt};
  if (const auto nu = node.find("nu")) family.damping = nu->non_negative();
  if (const auto rest = node.find("rest_length")) family.rest_length = rest->non_negative();
  return family;
}

// As for "springs": a spring's direction is undefined where its ends
// coincide (or are so close that their distance rounds to 0), and its force
// is not finite where their distance overflows.
void check_spring_lengths(const Node& node, const GridSpringFamily& f, Index nx, Index ny,
                          const SceneParticles& particles) {
  for (Index j = 0; j + f.dj < ny; ++j) {
    for (Index i = std::max<Index>(0, -f.di); i < nx - std::max<Index>(0, f.di); ++i) {
      const auto a = static_cast<std::size_t>(j * nx + i);
      const auto b = static_cast<std::size_t>((j + f.dj) * nx + i + f.di);
      const Real length = spring_length(node, particles.position[a], particles.position[b], static_cast<Index>(a),
                                        static_cast<Index>(b));
      if (length != 0) continue;
      node.fail("particles " + std::to_string(a) + " and " + std::to_string(b) + " coincide at " +
                point_text(particles.position[a]) +
                ": the spring's direction is undefined; expected distinct initial positions");
    }
  }
}

}  // namespace

std::shared_ptr<const Force> read_grid_springs(const Node& force, const SceneParticles& particles) {
  force.expect_object({"type", "nx", "ny", "families"});
  const Index nx = grid_size(force.at("nx"), particles.size());
  const Node ny_node = force.at("ny");
  const Index ny = grid_size(ny_node, particles.size());
  if (nx * ny > particles.size()) {
    ny_node.fail("a " + std::to_string(nx) + " x " + std::to_string(ny) + " grid needs " + std::to_string(nx * ny) +
                 " particles, the scene has " + std::to_string(particles.size()) +
                 ": expected nx ny <= the particle count (the grid is the first nx ny particles)");
  }
  const Node list = force.at("families");
  list.expect_array();
  std::vector<GridSpringFamily> families;
  for (std::size_t k = 0; k < list.size(); ++k) {
    families.push_back(read_family(list[k], nx, ny));
    check_spring_lengths(list[k], families.back(), nx, ny, particles);
  }
  Matrix3X positions(3, particles.size());
  for (Index p = 0; p < particles.size(); ++p) positions.col(p) = particles.position[static_cast<std::size_t>(p)];
  return std::make_shared<GridSprings>(nx, ny, std::move(families), positions);
}

ordered_json grid_springs_json(const GridSprings& grid) {
  ordered_json families = ordered_json::array();
  for (const GridSpringFamily& f : grid.families()) {
    ordered_json family = {{"offset", {f.di, f.dj}}, {"k", f.stiffness}, {"nu", f.damping}};
    // Absent: each spring's initial length, recomputed by the reader.
    if (f.rest_length) family["rest_length"] = *f.rest_length;
    families.push_back(std::move(family));
  }
  return {{"type", "grid-springs"}, {"nx", grid.nx()}, {"ny", grid.ny()}, {"families", std::move(families)}};
}

}  // namespace odeval::detail

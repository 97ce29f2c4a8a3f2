#include <odeval/core/forces/springs.hpp>
#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/scene.hpp>

#include <odeval/core/number_text.hpp>
#include "scene_parts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace odeval::detail {

using json_input::Node;

namespace {

// Every particle needs a finite mass > 0, which a share of a valid total can
// miss: it underflows to 0 (a tiny total over many vertices), or an area
// overflows (huge coordinates) and the share is NaN.
VectorX checked_masses(const Node& mesh, const VectorX& mass, const std::string& rule) {
  for (Index i = 0; i < mass.size(); ++i) {
    if (std::isfinite(mass[i]) && mass[i] > 0) continue;
    mesh.at("mass").fail("the total mass " + number_text(mesh.at("mass").positive()) + " shared by " +
                         std::to_string(mass.size()) + " vertices (\"" + rule + "\") gives vertex " +
                         std::to_string(i + 1) + " a mass of " + number_text(mass[i]) +
                         ": expected a finite mass > 0 for every vertex");
  }
  return mass;
}

// The mesh's vertex masses: the total spread equally, or in proportion to
// each vertex's share of the surface.
VectorX vertex_masses(const Node& mesh, const ObjMesh& obj) {
  const Real total = mesh.at("mass").positive();
  const Index n = obj.vertices.cols();
  const std::string rule = mesh.find("mass_distribution") ? mesh.at("mass_distribution").choice({"uniform", "area"})
                                                          : std::string("uniform");
  if (rule == "uniform") return checked_masses(mesh, VectorX::Constant(n, total / static_cast<Real>(n)), rule);
  const VectorX area = vertex_areas(obj);
  const Real surface = area.sum();
  for (Index i = 0; i < n; ++i) {
    if (!(area[i] > 0)) {
      mesh.at("mass_distribution")
          .fail("vertex " + std::to_string(i + 1) +
                " has no area (it belongs to no face, or only to degenerate ones): its mass would be zero; expected "
                "\"uniform\", or a mesh whose every vertex lies on a face of non-zero area");
    }
  }
  return checked_masses(mesh, total * area / surface, rule);
}

// The vertex indices (0-based) to pin: a list of 0-based indices, or
// {"highest": n}: the n vertices of largest y (ties: the lower index first).
std::vector<Index> pinned_vertices(const Node& rule, const ObjMesh& obj) {
  const Index n = obj.vertices.cols();
  std::vector<Index> out;
  if (rule.value().is_array()) {
    for (std::size_t k = 0; k < rule.size(); ++k) out.push_back(rule[k].index(n, "a mesh vertex index (0-based)"));
    return out;
  }
  if (!rule.value().is_object()) rule.fail_expected("an array of vertex indices or {\"highest\": n}");
  rule.expect_object({"highest"});
  const Node count = rule.at("highest");
  const long long highest = count.integer();
  if (highest < 0 || highest > n) {
    count.fail_expected("a vertex count in [0, " + std::to_string(n) + "]");
  }
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return obj.vertices(1, a) > obj.vertices(1, b); });
  order.resize(static_cast<std::size_t>(highest));
  return order;
}

}  // namespace

std::shared_ptr<const Force> read_mesh(const Node& mesh, const std::filesystem::path& base_directory,
                                       const MeshReader& mesh_reader, SceneParticles& out) {
  mesh.expect_object({"file", "mass", "mass_distribution", "pinned", "k", "nu"});
  const Node file_node = mesh.at("file");
  const std::filesystem::path file = base_directory / file_node.string();
  ObjMesh obj;
  try {
    obj = mesh_reader(file);
  } catch (const SceneError& e) {
    throw SceneError(std::string(e.what()) + " (the mesh of " + std::string(mesh.source()) + " " + file_node.where() +
                     ")");
  }
  const VectorX mass = vertex_masses(mesh, obj);
  const Index first = out.size();
  for (Index i = 0; i < obj.vertices.cols(); ++i) {
    out.mass.push_back(mass[i]);
    out.pinned.push_back(false);
    out.position.push_back(obj.vertices.col(i));
    out.velocity.push_back(Vec3::Zero());
  }
  if (const auto rule = mesh.find("pinned")) {
    for (Index v : pinned_vertices(*rule, obj)) out.pinned[static_cast<std::size_t>(first + v)] = true;
  }
  const Real k = mesh.at("k").non_negative();
  const Real nu = mesh.find("nu") ? mesh.at("nu").non_negative() : Real{0};
  std::vector<Spring> springs;
  for (const auto& [a, b] : mesh_edges(obj)) {
    const Real length =
        spring_length(file_node, obj.vertices.col(a), obj.vertices.col(b), a + 1, b + 1, "mesh vertices");
    if (length == 0) {
      file_node.fail("mesh vertices " + std::to_string(a + 1) + " and " + std::to_string(b + 1) +
                     " share an edge but coincide at " + point_text(obj.vertices.col(a)) +
                     ": expected edges of non-zero length");
    }
    springs.push_back({first + a, first + b, k, length, nu});
  }
  return std::make_shared<SpringNetwork>(std::move(springs), out.size());
}

}  // namespace odeval::detail

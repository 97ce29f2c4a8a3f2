#pragma once
// The pieces of the scene reader and writer (docs/scene-format.md), one section
// of the format each. Scene-internal.

#include <odeval/core/force.hpp>
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/problems/closed_form.hpp>
#include <odeval/problems/scene.hpp>

#include <odeval/json_input/json_node.hpp>

#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace odeval::detail {

using json_input::Node;

using json_input::Node;

// Particles as they are read, before the ParticleSystem is built.
struct SceneParticles {
  std::vector<Real> mass;
  std::vector<bool> pinned;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  [[nodiscard]] Index size() const { return static_cast<Index>(mass.size()); }
};

// /particles: appends every particle.
void read_particles(const Node& particles, SceneParticles& out);

// /mesh: appends the OBJ file's vertices as particles and returns the spring
// network of its edges. Relative paths are taken from `base_directory`; the
// mesh itself comes from `mesh_reader`.
[[nodiscard]] std::shared_ptr<const Force> read_mesh(const Node& mesh, const std::filesystem::path& base_directory,
                                                     const MeshReader& mesh_reader, SceneParticles& out);

// /forces/k.
[[nodiscard]] std::shared_ptr<const Force> read_force(const Node& force, const SceneParticles& particles);
[[nodiscard]] nlohmann::ordered_json force_json(const Force& force);

// /forces/k of type "grid-springs" (scene_grid_springs.cpp).
[[nodiscard]] std::shared_ptr<const Force> read_grid_springs(const Node& force, const SceneParticles& particles);
[[nodiscard]] nlohmann::ordered_json grid_springs_json(const GridSprings& grid);

// /closed_form.
[[nodiscard]] ClosedForm read_closed_form(const Node& form, Index particles);
[[nodiscard]] nlohmann::ordered_json closed_form_json(const ClosedForm& form);

// The initial distance of a spring's ends `a` and `b` (in messages: "<what>
// <i> and <j>"), from which its direction and default rest length come.
// Fails at `node` where the distance overflows: Eigen's norm squares it, so
// ends about 1e154 apart give infinity, and the spring's force would not be
// finite.
[[nodiscard]] Real spring_length(const Node& node, const Vec3& a, const Vec3& b, Index i, Index j,
                                 std::string_view what = "particles");

// "(x, y, z)" for messages.
[[nodiscard]] std::string point_text(const Vec3& p);

}  // namespace odeval::detail

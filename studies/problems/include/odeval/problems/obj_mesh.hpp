#pragma once
// Wavefront OBJ import for scene meshes: vertices (v) and polygonal faces (f);
// every other statement (vt, vn, g, o, s, usemtl, ...) is ignored.

#include <odeval/core/real.hpp>

#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

namespace odeval {

struct ObjMesh {
  Matrix3X vertices;                      // one column per vertex
  std::vector<std::vector<Index>> faces;  // 0-based vertex indices, >= 3 per face
};

// Throws SceneError naming `source_name` and the line on bad indices,
// non-numeric or non-finite coordinates, degenerate faces, or no faces.
[[nodiscard]] ObjMesh parse_obj(std::string_view text, std::string_view source_name);
[[nodiscard]] ObjMesh read_obj(const std::filesystem::path& file);

// The face edges, each once (i < j), in order of first appearance.
[[nodiscard]] std::vector<std::pair<Index, Index>> mesh_edges(const ObjMesh& mesh);

// Each vertex's share of the surface: a third of the area of every triangle
// it belongs to (polygons are split as fans from their first vertex).
[[nodiscard]] VectorX vertex_areas(const ObjMesh& mesh);

}  // namespace odeval

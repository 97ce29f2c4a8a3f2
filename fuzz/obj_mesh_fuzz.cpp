// libFuzzer target: the OBJ mesh reader (parse_obj), then the edges and
// vertex areas that a scene takes from an accepted mesh.
//
// Input: the text of an OBJ file. A SceneError is the reader's answer to a
// bad mesh, a normal outcome. Any other exception, a sanitizer report or a
// mesh that breaks what obj_mesh.hpp promises is a finding.
#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "obj_mesh_fuzz: %s\n", what.c_str());
  std::abort();
}

// obj_mesh.hpp: at least one face; each of >= 3 distinct vertices in range.
void check_faces(const odeval::ObjMesh& mesh) {
  if (mesh.faces.empty()) finding("a mesh without faces was accepted");
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() < 3) finding("face " + std::to_string(f) + " has fewer than 3 vertices");
    const std::set<odeval::Index> distinct(face.begin(), face.end());
    if (distinct.size() != face.size()) finding("face " + std::to_string(f) + " repeats a vertex");
    if (*distinct.begin() < 0 || *distinct.rbegin() >= mesh.vertices.cols()) {
      finding("face " + std::to_string(f) + " has a vertex index out of range");
    }
  }
}

// Each edge once, i < j.
void check_edges(const odeval::ObjMesh& mesh) {
  const auto edges = odeval::mesh_edges(mesh);
  const std::set<std::pair<odeval::Index, odeval::Index>> distinct(edges.begin(), edges.end());
  if (distinct.size() != edges.size()) finding("mesh_edges lists an edge twice");
  for (const auto& [i, j] : edges) {
    if (!(i < j)) finding("mesh_edges gives an edge (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<odeval::ObjMesh> mesh;
  try {
    mesh = odeval::parse_obj(text, "fuzz.obj");
  } catch (const odeval::SceneError&) {
    return 0;
  }
  check_faces(*mesh);
  check_edges(*mesh);
  (void)odeval::vertex_areas(*mesh);
  return 0;
}

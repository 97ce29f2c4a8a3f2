#pragma once
// Scene files: a JSON description of a problem (format: docs/scene-format.md).
//
// Every built-in problem can be written as a scene and read back as an
// identical Problem: numbers are written in their shortest round-trip form,
// so states, masses and force parameters come back bit for bit.

#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/problem.hpp>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace odeval {

// A rejected scene or mesh. The message names the file and the place (a JSON
// pointer such as /particles/3/mass, or file.obj:12), what was found and what
// was expected.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kSceneSchemaVersion = 1;

// Reads and validates a scene file; a mesh it names is found relative to the
// scene file's directory. Throws SceneError.
[[nodiscard]] Problem read_scene(const std::filesystem::path& file);

// Reads the mesh a scene names, given its path (a relative one already
// joined to the base directory); throws SceneError. By default read_obj; a
// test or a fuzzer may serve meshes from memory instead.
using MeshReader = std::function<ObjMesh(const std::filesystem::path& file)>;

// Parses scene text; `source_name` names it in messages and, when
// `base_directory` is empty, a relative mesh path is taken from the current
// directory. Throws SceneError.
[[nodiscard]] Problem parse_scene(std::string_view text, std::string_view source_name,
                                  const std::filesystem::path& base_directory = {},
                                  const MeshReader& mesh_reader = read_obj);

// The scene text of a problem (for `odeval export`), ending in a newline.
// Throws std::invalid_argument when the problem holds a force that a scene
// cannot express.
[[nodiscard]] std::string write_scene(const Problem& problem);

}  // namespace odeval

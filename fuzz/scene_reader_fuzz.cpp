// libFuzzer target: the scene reader (parse_scene), and the scene writer on
// every scene it accepts.
//
// Input: the scene's JSON text, optionally followed by a NUL byte and the
// text of an OBJ mesh, which stands for whatever mesh file the scene names
// (no file is ever opened, so a run does not depend on the machine's files).
// JSON text cannot hold a raw NUL, so the split loses no scene.
//
// A SceneError is the reader's answer to a bad scene, a normal outcome. Any
// other exception, a sanitizer report or a broken round trip is a finding.
#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_reader_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// The mesh of the input, under any name; without one a scene's mesh cannot be
// opened, as a missing file.
odeval::MeshReader input_mesh(std::optional<std::string_view> obj) {
  return [obj](const std::filesystem::path& file) {
    if (!obj) throw odeval::SceneError(file.string() + ": cannot open the mesh file");
    return odeval::parse_obj(*obj, file.string());
  };
}

// An accepted scene, written out, must read back as the same problem: writing
// it again gives the same text (the writer keeps every number bit for bit,
// and a mesh is written as its particles and springs).
void check_round_trip(const odeval::Problem& problem) {
  const std::string written = odeval::write_scene(problem);
  std::optional<odeval::Problem> back;
  try {
    back = odeval::parse_scene(written, "written.json");
  } catch (const odeval::SceneError& e) {
    finding("the scene writer wrote a scene that the reader rejects:", std::string(e.what()) + "\n" + written);
  }
  const std::string rewritten = odeval::write_scene(*back);
  if (rewritten != written) finding("written, read and written again, the scene changed:", written + rewritten);
}

// A little work on the problem read: forces and energy at the initial state.
// Their values may be anything; they must not trip a sanitizer.
void evaluate(const odeval::Problem& problem) {
  odeval::Matrix3X a(3, problem.system.size());
  problem.system.accelerations(problem.t0, problem.initial.x(), problem.initial.v(), a);
  (void)problem.system.energy(problem.initial, problem.t0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view scene = input.substr(0, nul);
  const std::optional<std::string_view> obj =
      nul == std::string_view::npos ? std::nullopt : std::optional(input.substr(nul + 1));
  std::optional<odeval::Problem> problem;
  try {
    problem = odeval::parse_scene(scene, "fuzz.json", {}, input_mesh(obj));
  } catch (const odeval::SceneError&) {
    return 0;
  }
  check_round_trip(*problem);
  evaluate(*problem);
  return 0;
}

#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/scene.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace odeval {

namespace {

class ObjParser {
 public:
  explicit ObjParser(std::string_view source) : source_(source) {}

  ObjMesh parse(std::string_view text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      ++line_;
      const std::size_t end = std::min(text.find('\n', start), text.size());
      statement(text.substr(start, end - start));
      start = end + 1;
    }
    if (mesh_.faces.empty()) {
      throw SceneError(std::string(source_) + ": no faces: expected at least one 'f' line (found " +
                       std::to_string(vertices_.size()) + " vertices and no face)");
    }
    mesh_.vertices.resize(3, static_cast<Index>(vertices_.size()));
    for (std::size_t i = 0; i < vertices_.size(); ++i) mesh_.vertices.col(static_cast<Index>(i)) = vertices_[i];
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(std::string(source_) + ":" + std::to_string(line_) + ": " + what);
  }

  static std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t begin = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > begin) out.push_back(line.substr(begin, i - begin));
    }
    return out;
  }

  void statement(std::string_view line) {
    line = line.substr(0, line.find('#'));
    const auto t = tokens(line);
    if (t.empty()) return;
    if (t[0] == "v") {
      vertex(t);
    } else if (t[0] == "f") {
      face(t);
    }
    // Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, ...) carries
    // nothing a particle system needs.
  }

  void vertex(const std::vector<std::string_view>& t) {
    static constexpr const char* kAxis[] = {"x", "y", "z"};
    if (t.size() < 4) {
      fail("vertex: expected 3 coordinates 'v x y z', found " + std::to_string(t.size() - 1));
    }
    Vec3 p;
    for (int c = 0; c < 3; ++c) {
      const std::string_view word = t[static_cast<std::size_t>(c) + 1];
      Real value = 0;
      const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (ec != std::errc() || ptr != word.data() + word.size()) {
        fail(std::string("vertex ") + kAxis[c] + " coordinate: expected a number, found '" + std::string(word) + "'");
      }
      if (!std::isfinite(value)) {
        fail(std::string("vertex ") + kAxis[c] + " coordinate: expected a finite number, found '" + std::string(word) +
             "'");
      }
      p[c] = value;
    }
    vertices_.push_back(p);
  }

  void face(const std::vector<std::string_view>& t) {
    if (t.size() < 4) fail("face: expected at least 3 vertices, found " + std::to_string(t.size() - 1));
    std::vector<Index> f;
    const long long count = static_cast<long long>(vertices_.size());
    for (std::size_t k = 1; k < t.size(); ++k) {
      // "i", "i/t", "i/t/n" or "i//n": the vertex index comes first.
      const std::string_view word = t[k].substr(0, t[k].find('/'));
      long long index = 0;
      const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), index);
      const bool integer = ec == std::errc() && ptr == word.data() + word.size();
      // Positive indices count from 1; negative ones back from the last vertex read.
      const long long resolved = index > 0 ? index - 1 : count + index;
      if (!integer || index == 0 || resolved < 0 || resolved >= count) {
        fail("face vertex index: expected an integer in [1, " + std::to_string(count) + "] or [-" +
             std::to_string(count) + ", -1] (vertices defined so far: " + std::to_string(count) + "), found '" +
             std::string(t[k]) + "'");
      }
      f.push_back(static_cast<Index>(resolved));
    }
    // Sorted, a repeated vertex lies beside its twin: n log n for a face of n
    // vertices, where comparing each with those before it took n^2 / 2 (one
    // face of 50 000 vertices, 800 KB of OBJ: 20 s under ASan).
    std::vector<Index> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    if (const auto twin = std::adjacent_find(sorted.begin(), sorted.end()); twin != sorted.end()) {
      fail("face: vertex " + std::to_string(*twin + 1) + " appears twice: expected distinct vertices");
    }
    mesh_.faces.push_back(std::move(f));
  }

  std::string_view source_;
  std::size_t line_ = 0;
  std::vector<Vec3> vertices_;
  ObjMesh mesh_;
};

}  // namespace

ObjMesh parse_obj(std::string_view text, std::string_view source_name) { return ObjParser(source_name).parse(text); }

ObjMesh read_obj(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the mesh file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_obj(text.str(), file.string());
}

std::vector<std::pair<Index, Index>> mesh_edges(const ObjMesh& mesh) {
  std::vector<std::pair<Index, Index>> edges;
  std::set<std::pair<Index, Index>> seen;
  for (const auto& f : mesh.faces) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      const Index a = f[k];
      const Index b = f[(k + 1) % f.size()];
      const std::pair<Index, Index> edge{std::min(a, b), std::max(a, b)};
      if (seen.insert(edge).second) edges.push_back(edge);
    }
  }
  return edges;
}

VectorX vertex_areas(const ObjMesh& mesh) {
  VectorX area = VectorX::Zero(mesh.vertices.cols());
  for (const auto& f : mesh.faces) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 a = mesh.vertices.col(f[0]);
      const Vec3 b = mesh.vertices.col(f[k]);
      const Vec3 c = mesh.vertices.col(f[k + 1]);
      const Real third = (b - a).cross(c - a).norm() / 6;
      area[f[0]] += third;
      area[f[k]] += third;
      area[f[k + 1]] += third;
    }
  }
  return area;
}

}  // namespace odeval

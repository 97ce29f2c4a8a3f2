// OBJ import: parsing, edges, areas, and meshes in scenes.
#include <odeval/core/forces/springs.hpp>
#include <odeval/problems/obj_mesh.hpp>
#include <odeval/problems/scene.hpp>

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace odeval {
namespace {

const std::string kData = ODEVAL_PROBLEMS_TEST_DATA;
const std::string kMeshes = std::string(ODEVAL_PROBLEMS_SOURCE_DIR) + "/meshes";

void expect_obj_rejected(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    (void)parse_obj(text, "m.obj");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
  }
}

const SpringNetwork& springs_of(const Problem& p) {
  const auto* s = dynamic_cast<const SpringNetwork*>(p.system.forces().back().get());
  if (s == nullptr) throw std::logic_error("the mesh springs come last");
  return *s;
}

TEST(ObjMesh, ParsesVerticesAndEveryFaceIndexForm) {
  const ObjMesh mesh = read_obj(kData + "/square.obj");
  ASSERT_EQ(mesh.vertices.cols(), 4);
  EXPECT_EQ(mesh.vertices.col(2), Vec3(1, 1, 0));
  ASSERT_EQ(mesh.faces.size(), 2u);
  EXPECT_EQ(mesh.faces[1], (std::vector<Index>{0, 2, 3}));  // 1/1/1 3/3/3 -1/4/4
}

TEST(ObjMesh, IgnoresStatementsItDoesNotNeed) {
  const ObjMesh mesh = parse_obj(
      "mtllib a.mtl\r\no thing\nv 0 0 0 1\nvt 0 0\nvn 0 0 1\nv 1 0 0\nv 0 1 0\n"
      "g group\nusemtl red\ns 1\nf 1//1 2//1 3//1 # a comment\nl 1 2\n",
      "m.obj");
  EXPECT_EQ(mesh.vertices.cols(), 3);
  EXPECT_EQ(mesh.faces.size(), 1u);
}

TEST(ObjMesh, EachEdgeOnce) {
  const ObjMesh square = read_obj(kData + "/square.obj");
  // Two triangles share the diagonal 1-3: 5 edges, not 6.
  EXPECT_EQ(mesh_edges(square), (std::vector<std::pair<Index, Index>>{{0, 1}, {1, 2}, {0, 2}, {2, 3}, {0, 3}}));
  // The shipped patch: 5 x 5 vertices, 4 x 4 quads: 2 * 5 * 4 = 40 edges.
  EXPECT_EQ(mesh_edges(read_obj(kMeshes + "/cloth-patch.obj")).size(), 40u);
}

TEST(ObjMesh, VertexAreasAreAThirdOfEachTriangle) {
  const VectorX area = vertex_areas(read_obj(kData + "/square.obj"));
  // Triangles of area 1/2: vertices 1 and 3 are in both.
  EXPECT_DOUBLE_EQ(area[0], 1.0 / 3);
  EXPECT_DOUBLE_EQ(area[1], 1.0 / 6);
  EXPECT_DOUBLE_EQ(area[2], 1.0 / 3);
  EXPECT_DOUBLE_EQ(area[3], 1.0 / 6);
}

TEST(ObjMesh, RejectsBadIndices) {
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                      {"m.obj:4: face vertex index: expected an integer in [1, 3] or [-3, -1]", "found '4'"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", {"m.obj:4:", "found '0'"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", {"m.obj:4:", "found '-4'"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", {"m.obj:4:", "found 'x'"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2.5\n", {"m.obj:4:", "found '2.5'"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nf 1 2\n", {"m.obj:3: face: expected at least 3 vertices, found 2"});
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1\n", {"m.obj:4: face: vertex 1 appears twice"});
}

// Seen reading the reader for fuzz/obj_mesh_fuzz.cpp: repeated vertices were
// found by comparing each with every one before it, so one face of 50 000
// vertices (800 KB) took 20 s under ASan. A large face, and one whose
// repeated vertex is far from its twin.
TEST(ObjMesh, RepeatedVerticesInALargeFace) {
  constexpr int kVertices = 20000;
  std::string obj;
  std::string face = "f";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "v " + a
  // temporary string.
  for (int i = 0; i < kVertices; ++i) {
    obj += "v ";
    obj += std::to_string(i);
    obj += " ";
    obj += std::to_string(i % 7);
    obj += " 0\n";
    face += ' ';
    face += std::to_string(i + 1);
  }
  EXPECT_EQ(parse_obj(obj + face + "\n", "m.obj").faces.front().size(), std::size_t{kVertices});
  expect_obj_rejected(obj + face + " 17\n", {"m.obj:20001: face: vertex 17 appears twice"});
}

TEST(ObjMesh, RejectsNonNumericCoordinates) {
  expect_obj_rejected("v 0 0 0\nv 1 abc 0\n", {"m.obj:2: vertex y coordinate: expected a number, found 'abc'"});
  expect_obj_rejected("v 0 0 nan\n", {"m.obj:1: vertex z coordinate: expected a finite number, found 'nan'"});
  expect_obj_rejected("v 0 0\n", {"m.obj:1: vertex: expected 3 coordinates 'v x y z', found 2"});
}

TEST(ObjMesh, RejectsAMeshWithoutFaces) {
  expect_obj_rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\n",
                      {"m.obj: no faces: expected at least one 'f' line", "found 3 vertices and no face"});
  expect_obj_rejected("", {"m.obj: no faces"});
}

TEST(MeshScene, VerticesBecomeParticlesAndEdgesSprings) {
  const Problem p = parse_scene(R"({"schema_version": 1,
      "particles": [{"mass": 5, "position": [9, 9, 9]}],
      "mesh": {"file": "square.obj", "mass": 2, "k": 7, "nu": 0.25, "pinned": [0]}})",
                                "mesh.json", kData);
  ASSERT_EQ(p.system.size(), 5);  // the explicit particle first, then the 4 vertices
  EXPECT_EQ(p.initial.x().col(3), Vec3(1, 1, 0));
  // Uniform by default: 2 / 4 per vertex.
  for (Index i = 1; i < 5; ++i) EXPECT_EQ(p.system.masses()[i], 0.5);
  EXPECT_TRUE(p.system.pinned(1));
  EXPECT_EQ(p.system.pinned_count(), 1);
  const auto& springs = springs_of(p).springs();
  ASSERT_EQ(springs.size(), 5u);
  for (const Spring& s : springs) {
    EXPECT_EQ(s.rest_length, (p.initial.x().col(s.j) - p.initial.x().col(s.i)).norm());
    EXPECT_EQ(s.stiffness, 7);
    EXPECT_EQ(s.damping, 0.25);
    EXPECT_GE(s.i, 1);  // offset past the explicit particle
  }
  EXPECT_DOUBLE_EQ(p.system.potential_energy(p.initial), 0);  // at rest length
}

TEST(MeshScene, MassByAreaAndTheHighestRule) {
  const Problem p = parse_scene(R"({"schema_version": 1,
      "mesh": {"file": "square.obj", "mass": 3, "mass_distribution": "area", "k": 1, "pinned": {"highest": 1}}})",
                                "mesh.json", kData);
  EXPECT_DOUBLE_EQ(p.system.masses()[0], 1.0);  // 3 * (1/3) / 1
  EXPECT_DOUBLE_EQ(p.system.masses()[1], 0.5);
  EXPECT_DOUBLE_EQ(p.system.masses().sum(), 3);
  // Vertices 2 and 3 are both at y = 1: the tie goes to the lower index.
  EXPECT_TRUE(p.system.pinned(2));
  EXPECT_EQ(p.system.pinned_count(), 1);
}

// Serves `obj` as whatever mesh file a scene names.
MeshReader mesh_text(const std::string& obj) {
  return [obj](const std::filesystem::path& file) { return parse_obj(obj, file.string()); };
}

TEST(MeshScene, MeshesCanComeFromMemory) {
  const Problem p = parse_scene(R"({"schema_version": 1, "mesh": {"file": "any.obj", "mass": 3, "k": 1}})", "mesh.json",
                                {}, mesh_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(p.system.size(), 3);
  EXPECT_EQ(p.system.masses()[2], 1);
}

// Seen reading the reader for fuzz/scene_reader_fuzz.cpp, and reproduced by
// it: a valid total mass can still give a vertex a mass of 0 (underflow) or
// NaN (areas that overflow), which threw std::invalid_argument out of the
// reader; so did edges whose length overflows.
TEST(MeshScene, VertexMassesAndEdgesMustBeFinite) {
  const auto rejected = [](const std::string& scene, const std::string& obj, std::initializer_list<std::string> parts) {
    try {
      (void)parse_scene(scene, "bad.json", {}, mesh_text(obj));
      ADD_FAILURE() << "accepted:\n" << scene;
    } catch (const SceneError& e) {
      const std::string what = e.what();
      for (const auto& part : parts) {
        EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
      }
    }
  };
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  rejected(
      R"({"schema_version": 1, "mesh": {"file": "m.obj", "mass": 5e-324, "k": 1}})", triangle,
      {"bad.json: /mesh/mass: the total mass 5e-324 shared by 3 vertices (\"uniform\") gives vertex 1 a mass of 0: "
       "expected a finite mass > 0 for every vertex"});
  const std::string huge = "v 0 0 0\nv 1e200 0 0\nv 0 1e200 0\nf 1 2 3\n";
  rejected(R"({"schema_version": 1, "mesh": {"file": "m.obj", "mass": 1, "mass_distribution": "area", "k": 1}})", huge,
           {"/mesh/mass: the total mass 1 shared by 3 vertices (\"area\") gives vertex 1 a mass of ",
            "nan: expected a finite mass > 0"});  // "nan" or "-nan"
  rejected(R"({"schema_version": 1, "mesh": {"file": "m.obj", "mass": 1, "k": 1}})", huge,
           {"/mesh/file: mesh vertices 1 and 2, at (0, 0, 0) and (1e+200, 0, 0), are too far apart for a spring"});
}

TEST(MeshScene, ShippedClothPatchScenePinsItsTopCorners) {
  const Problem p = read_scene(kMeshes + "/cloth-patch.json");
  EXPECT_EQ(p.name, "cloth-patch");
  ASSERT_EQ(p.system.size(), 25);
  EXPECT_EQ(p.system.pinned_count(), 2);
  EXPECT_TRUE(p.system.pinned(0));
  EXPECT_TRUE(p.system.pinned(4));
  EXPECT_NEAR(p.system.masses().sum(), 0.1, 1e-15);
  // By area: an interior vertex touches more triangles than a corner does.
  EXPECT_GT(p.system.masses()[12], p.system.masses()[24]);
  EXPECT_FALSE(p.conserves_momentum);
  // An exported mesh scene is an ordinary scene: particles and springs.
  const Problem back = parse_scene(write_scene(p), "patch.json");
  EXPECT_EQ(back.initial, p.initial);
  EXPECT_EQ(write_scene(back), write_scene(p));
}

}  // namespace
}  // namespace odeval

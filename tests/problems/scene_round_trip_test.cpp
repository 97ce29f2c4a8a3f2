// Export -> parse gives back an identical problem: same bits in the state,
// the masses and every force parameter, hence bit-identical trajectories.
#include <odeval/core/forces/grid_springs.hpp>
#include <odeval/core/integrate.hpp>
#include <odeval/core/integrator_catalog.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/problems/scene.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace odeval {
namespace {

bool same_bits(const VectorX& a, const VectorX& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(Real) * static_cast<std::size_t>(a.size())) == 0;
}

void expect_identical(const Problem& a, const Problem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.t0, b.t0);
  EXPECT_TRUE(same_bits(a.initial.data(), b.initial.data()));
  EXPECT_TRUE(same_bits(a.system.masses(), b.system.masses()));
  EXPECT_TRUE(same_bits(a.system.inverse_masses(), b.system.inverse_masses()));
  EXPECT_EQ(a.system.forces().size(), b.system.forces().size());
  EXPECT_EQ(a.scales.length, b.scales.length);
  EXPECT_EQ(a.scales.velocity, b.scales.velocity);
  EXPECT_EQ(a.scales.time, b.scales.time);
  EXPECT_EQ(a.scales.energy, b.scales.energy);
  EXPECT_EQ(a.scales.momentum, b.scales.momentum);
  EXPECT_EQ(a.scales.angular_momentum, b.scales.angular_momentum);
  EXPECT_EQ(a.run.t_end, b.run.t_end);
  EXPECT_EQ(a.run.output_interval, b.run.output_interval);
  EXPECT_EQ(a.run.dt_max, b.run.dt_max);
  EXPECT_EQ(a.run.levels, b.run.levels);
  EXPECT_EQ(a.run.drift_t_end, b.run.drift_t_end);
  EXPECT_EQ(a.run.drift_dt, b.run.drift_dt);
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.conserves_energy, b.conserves_energy);
  EXPECT_EQ(a.conserves_momentum, b.conserves_momentum);
  EXPECT_EQ(a.conserves_angular_momentum, b.conserves_angular_momentum);
  EXPECT_EQ(a.max_frequency, b.max_frequency);
  EXPECT_EQ(a.closed_form.has_value(), b.closed_form.has_value());
  EXPECT_EQ(static_cast<bool>(a.exact), static_cast<bool>(b.exact));
}

State run(const Problem& p, int steps) {
  const auto integrator = make_integrator("symplectic-euler");
  State s = p.initial;
  // Inside the stable range (h w_max < 2): a stiff problem's ladder may start
  // far outside it (cloth-stiff: at the frame time).
  const Real dt = p.max_frequency ? std::min(p.run.dt_max, 1 / *p.max_frequency) : p.run.dt_max;
  const auto outcome = integrate(p.system, *integrator, s, p.t0, dt, steps);
  EXPECT_FALSE(outcome.diverged);
  return s;
}

class SceneRoundTrip : public testing::TestWithParam<std::string_view> {};

TEST_P(SceneRoundTrip, ExportedSceneReadsBackIdentical) {
  const Problem original = make_problem(GetParam());
  const std::string text = write_scene(original);
  const Problem back = parse_scene(text, "exported.json");
  expect_identical(original, back);
  // Every force parameter came back: writing again gives the same text.
  EXPECT_EQ(write_scene(back), text);
  // Trajectories agree bit for bit.
  EXPECT_TRUE(same_bits(run(original, 300).data(), run(back, 300).data()));
  if (original.exact) {
    const Real t = original.t0 + 0.77 * original.scales.time;
    EXPECT_TRUE(same_bits(original.exact(t).data(), back.exact(t).data()));
  }
}

std::vector<std::string_view> catalog_names() {
  std::vector<std::string_view> names;
  for (const auto& e : problem_catalog()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryProblem, SceneRoundTrip, testing::ValuesIn(catalog_names()),
                         [](const testing::TestParamInfo<std::string_view>& info) {
                           std::string name(info.param);
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// A cloth is written as its grid ("grid-springs"), and read back as one: the
// stencil kernel survives the round trip, rest lengths recomputed from the
// positions come back bit for bit, and so does the motion. With bending
// springs, and with a family whose rest length is given.
TEST(SceneRoundTrip, GridSpringsStayAGrid) {
  Problem original = make_problem("cloth", {.cloth_size = 7, .cloth_bending = true});
  const std::string text = write_scene(original);
  EXPECT_NE(text.find("\"type\": \"grid-springs\""), std::string::npos) << text;
  EXPECT_NE(text.find("{\"offset\": [-1, 1], \"k\": 50.0, \"nu\": 0.02}"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"springs\""), std::string::npos) << "written as an edge list";
  const Problem back = parse_scene(text, "cloth.json");
  const auto* grid = dynamic_cast<const GridSprings*>(back.system.forces().front().get());
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->families().size(), 6u);
  const auto* before = dynamic_cast<const GridSprings*>(original.system.forces().front().get());
  ASSERT_NE(before, nullptr);
  const std::vector<Spring> a = before->edges(), b = grid->edges();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].rest_length, b[k].rest_length) << k;
  EXPECT_EQ(write_scene(back), text);
  EXPECT_TRUE(same_bits(run(original, 300).data(), run(back, 300).data()));

  // One family with a rest length of its own (shortened shear springs).
  std::vector<GridSpringFamily> families = before->families();
  families[2].rest_length = 0.2;
  std::vector<bool> pinned;
  for (Index i = 0; i < original.system.size(); ++i) pinned.push_back(original.system.pinned(i));
  ParticleSystem system(original.system.masses(), pinned);
  system.add(std::make_shared<GridSprings>(7, 7, families, original.initial.x()));
  system.add(original.system.forces().back());
  original.system = system;
  const std::string given = write_scene(original);
  EXPECT_NE(given.find("\"rest_length\": 0.2"), std::string::npos);
  const Problem given_back = parse_scene(given, "cloth.json");
  EXPECT_EQ(write_scene(given_back), given);
  EXPECT_TRUE(same_bits(run(original, 300).data(), run(given_back, 300).data()));
}

TEST(SceneWriter, WritesOneParticlePerLineWithTheSchemaVersion) {
  const std::string text = write_scene(make_problem("spring"));
  EXPECT_EQ(text.rfind("{\n  \"schema_version\": 1,\n", 0), 0u) << text;
  EXPECT_NE(text.find("{\"mass\": 1.0, \"position\": [10.3, 0.0, 0.0], \"velocity\": [0.4, 0.0, 0.0]}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"kind\": \"oscillator\""), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(SceneReader, DefaultsFollowTheForcesWhenTheSceneIsSilent) {
  const Problem p = parse_scene(R"({"schema_version": 1,
    "particles": [{"mass": 1, "position": [0, 0, 0]}, {"mass": 2, "position": [1, 0, 0], "velocity": [0, 1, 0]}],
    "forces": [{"type": "springs", "springs": [{"i": 0, "j": 1, "k": 3}]}]})",
                                "two.json");
  EXPECT_EQ(p.name, "two");
  EXPECT_TRUE(p.conserves_energy);
  EXPECT_TRUE(p.conserves_momentum);
  EXPECT_TRUE(p.conserves_angular_momentum);
  EXPECT_FALSE(p.exact);
  EXPECT_FALSE(p.max_frequency);
  EXPECT_EQ(p.stiffness, Stiffness::nonstiff);
  EXPECT_EQ(p.run.levels, RunSettings{}.levels);
  EXPECT_EQ(p.scales.length, 1);
  // Rest length defaults to the initial distance; damping to zero.
  EXPECT_DOUBLE_EQ(p.system.potential_energy(p.initial), 0);
  const Problem dragged = parse_scene(R"({"schema_version": 1,
    "particles": [{"mass": 1, "position": [0, 0, 0]}], "forces": [{"type": "drag", "c": 0.5}, {"type": "uniform-gravity"}]})",
                                      "drag.json");
  EXPECT_FALSE(dragged.conserves_energy);
  EXPECT_FALSE(dragged.conserves_momentum);
}

// Found by fuzz/scene_reader_fuzz.cpp: the default dt_max (0.1) did not
// divide the default output interval (1), so a scene without run settings
// was written back as one that the reader rejects, and one that gave some of
// them was rejected for a dt_max it did not give.
TEST(SceneReader, DefaultRunSettingsReadBack) {
  const std::string particles = R"("particles": [{"mass": 1, "position": [0, 0, 0]}])";
  const Problem silent = parse_scene(R"({"schema_version": 1, )" + particles + "}", "silent.json");
  EXPECT_EQ(std::fmod(silent.run.output_interval, silent.run.dt_max), 0);
  const std::string text = write_scene(silent);
  EXPECT_EQ(write_scene(parse_scene(text, "silent.json")), text);
  const Problem some = parse_scene(R"({"schema_version": 1, "run": {"t_end": 2}, )" + particles + "}", "some.json");
  EXPECT_EQ(some.run.t_end, 2);
  EXPECT_EQ(some.run.dt_max, silent.run.dt_max);
}

TEST(SceneReader, TheDocumentedExampleIsAValidScene) {
  std::ifstream in(std::string(ODEVAL_DOCS_DIR) + "/scene-format.md");
  ASSERT_TRUE(in);
  std::ostringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::size_t begin = text.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = text.find("```", begin + 8);
  const Problem p = parse_scene(text.substr(begin + 8, end - begin - 8), "scene-format.md");
  EXPECT_EQ(p.name, "anchored-spring");
  EXPECT_NEAR(p.system.energy(p.initial), 0.125, 1e-15);
  ASSERT_TRUE(p.exact);
  // The same problem as the built-in spring, so the same exact solution.
  EXPECT_LE((p.exact(2.5).data() - make_problem("spring").exact(2.5).data()).cwiseAbs().maxCoeff(), 0);
}

TEST(SceneReader, ZeroDampingIsValid) {
  EXPECT_NO_THROW((void)parse_scene(R"({"schema_version": 1,
    "particles": [{"mass": 1, "position": [0, 0, 0]}, {"mass": 1, "position": [1, 0, 0]}],
    "forces": [{"type": "springs", "springs": [{"i": 0, "j": 1, "k": 1, "nu": 0}]}, {"type": "drag", "c": 0}]})",
                                    "zero.json"));
}

}  // namespace
}  // namespace odeval

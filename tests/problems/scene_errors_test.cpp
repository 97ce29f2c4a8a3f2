// Every rejection names the file and the place, what was found and what was
// expected (what a user needs to fix the file).
#include <odeval/problems/scene.hpp>

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace odeval {
namespace {

// Fails unless parsing `text` throws a SceneError whose message holds every
// one of `parts`.
void expect_rejected(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    (void)parse_scene(text, "bad.json", ODEVAL_PROBLEMS_TEST_DATA);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
  }
}

// A valid scene with `particles` and `forces` spliced in.
std::string scene(const std::string& particles, const std::string& forces = "[]") {
  return R"({"schema_version": 1, "particles": )" + particles + R"(, "forces": )" + forces + "}";
}

const std::string kTwo = R"([{"mass": 1, "position": [0, 0, 0]}, {"mass": 1, "position": [1, 0, 0]}])";

std::string springs(const std::string& spring) { return R"([{"type": "springs", "springs": [)" + spring + "]}]"; }

TEST(SceneErrors, MalformedJsonGivesLineAndColumn) {
  expect_rejected("{\"schema_version\": 1,\n  \"particles\": [}\n",
                  {"bad.json:2:", "malformed JSON", "unexpected '}'"});
  expect_rejected("", {"bad.json:1:1: malformed JSON", "expected"});
}

TEST(SceneErrors, UnknownKeysSuggestTheClosest) {
  expect_rejected(
      scene(R"([{"mas": 1, "position": [0, 0, 0]}])"),
      {"bad.json: /particles/0/mas: unknown key 'mas'; did you mean 'mass'?", "expected one of: name, mass"});
  expect_rejected(R"({"schema_version": 1, "particles": [{"mass": 1, "position": [0, 0, 0]}], "forcse": []})",
                  {"/forcse: unknown key 'forcse'; did you mean 'forces'?"});
  expect_rejected(scene(kTwo, R"([{"type": "sprngs"}])"),
                  {"/forces/0/type: unknown value 'sprngs'; did you mean 'springs'?"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1, "k": 1, "damping": 0.1})")),
                  {"/forces/0/springs/0/damping: unknown key 'damping'", "expected one of: i, j, k, rest_length, nu"});
}

TEST(SceneErrors, WrongTypes) {
  expect_rejected(scene(R"([{"mass": "one", "position": [0, 0, 0]}])"),
                  {"/particles/0/mass: expected a finite number > 0, found a string (\"one\")"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 0]}])"),
                  {"/particles/0/position: expected an array of 3 numbers [x, y, z], found an array of 2"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 0, 0], "pinned": "yes"}])"),
                  {"/particles/0/pinned: expected true or false, found a string"});
  expect_rejected(scene(R"({"mass": 1})"), {"/particles: expected an array, found an object"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0.5, "j": 1, "k": 1})")),
                  {"/forces/0/springs/0/i: expected a particle index (an integer in [0, 2)), found the number 0.5"});
  expect_rejected(R"([1, 2])", {"bad.json: /: expected an object, found an array of 2"});
}

TEST(SceneErrors, MissingRequiredFields) {
  expect_rejected(R"({"particles": []})", {"bad.json: /: missing required key 'schema_version'"});
  expect_rejected(R"({"schema_version": 1})", {"/: missing required key 'particles'"});
  expect_rejected(scene(R"([{"position": [0, 0, 0]}])"), {"/particles/0: missing required key 'mass'"});
  expect_rejected(scene(R"([{"mass": 1}])"), {"/particles/0: missing required key 'position'"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1})")), {"/forces/0/springs/0: missing required key 'k'"});
  expect_rejected(scene(kTwo, R"([{"g": [0, -1, 0]}])"), {"/forces/0: missing required key 'type'"});
  expect_rejected(scene("[]"), {"/particles: expected at least one particle, found none"});
}

TEST(SceneErrors, WrongSchemaVersion) {
  expect_rejected(R"({"schema_version": 2, "particles": []})", {"/schema_version: expected 1, found the number 2"});
}

TEST(SceneErrors, MassMustBePositiveAndFinite) {
  for (const std::string mass : {"0", "-1", "-0.0"}) {
    SCOPED_TRACE(mass);
    expect_rejected(scene(R"([{"mass": )" + mass + R"(, "position": [0, 0, 0]}])"),
                    {"/particles/0/mass: expected a finite number > 0, found"});
  }
  expect_rejected(scene(R"([{"mass": -1, "position": [0, 0, 0]}])"), {"found the number -1"});
  // Beyond the range of a double: rejected by the parser, with its place.
  expect_rejected(scene(R"([{"mass": 1e999, "position": [0, 0, 0]}])"),
                  {"bad.json:1:46: number out of range: expected a finite number (a double), found 1e999"});
}

TEST(SceneErrors, PositionsAndVelocitiesMustBeFinite) {
  // JSON has no NaN or infinity literal; an overflowing number is the way to write one.
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 1e999, 0]}])"),
                  {"bad.json:1:65: number out of range: expected a finite number", "found 1e999"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 0, 0], "velocity": [-1e999, 0, 0]}])"),
                  {"bad.json:1:", "number out of range: expected a finite number", "found -1e999"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 0, NaN]}])"), {"bad.json:1:", "malformed JSON"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, null, 0]}])"),
                  {"/particles/0/position/1: expected a number, found null"});
}

TEST(SceneErrors, StiffnessDampingAndDragMustBeNonNegativeAndFinite) {
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1, "k": -1})")),
                  {"/forces/0/springs/0/k: expected a finite number >= 0, found the number -1"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1, "k": 1e999})")),
                  {"number out of range: expected a finite number", "found 1e999"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1, "k": 1, "nu": -0.1})")),
                  {"/forces/0/springs/0/nu: expected a finite number >= 0, found the number -0.1"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 1, "k": 1, "rest_length": -1})")),
                  {"/forces/0/springs/0/rest_length: expected a finite number >= 0"});
  expect_rejected(scene(kTwo, R"([{"type": "drag", "c": -0.5}])"),
                  {"/forces/0/c: expected a finite number >= 0, found the number -0.5"});
  expect_rejected(scene(kTwo, R"([{"type": "drag", "c": 1e999}])"), {"number out of range", "found 1e999"});
  expect_rejected(scene(kTwo, R"([{"type": "gravitation", "G": 0}])"), {"/forces/0/G: expected a finite number > 0"});
}

TEST(SceneErrors, SpringEndsMustBeTwoParticlesInRange) {
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 0, "k": 1})")),
                  {"/forces/0/springs/0/j: both ends are particle 0: expected two distinct particles"});
  expect_rejected(scene(kTwo, springs(R"({"i": 0, "j": 5, "k": 1})")),
                  {"/forces/0/springs/0/j: expected a particle index (an integer in [0, 2)), found the number 5"});
  expect_rejected(scene(kTwo, springs(R"({"i": -1, "j": 1, "k": 1})")),
                  {"/forces/0/springs/0/i: expected a particle index", "found the number -1"});
}

TEST(SceneErrors, SpringWithCoincidentEnds) {
  const std::string same = R"([{"mass": 1, "position": [1, 2, 3]}, {"mass": 1, "position": [1, 2, 3]}])";
  expect_rejected(scene(same, springs(R"({"i": 0, "j": 1, "k": 1, "rest_length": 0})")),
                  {"/forces/0/springs/0: particles 0 and 1 coincide at (1, 2, 3) (rest length 0)",
                   "expected distinct initial positions"});
  // The default rest length (the initial distance) is then 0 too.
  expect_rejected(scene(same, springs(R"({"i": 0, "j": 1, "k": 1})")), {"coincide at (1, 2, 3) (rest length 0)"});
}

TEST(SceneErrors, CoincidentBodiesUnderUnsoftenedGravitation) {
  const std::string same = R"([{"mass": 1, "position": [0, 0, 0]}, {"mass": 1, "position": [1, 0, 0]},
                               {"mass": 1, "position": [1, 0, 0]}])";
  expect_rejected(scene(same, R"([{"type": "gravitation", "G": 1}])"),
                  {"/forces/0: particles 1 and 2 coincide at (1, 0, 0): unsoftened gravitation is singular",
                   "expected distinct positions or softening > 0"});
  EXPECT_NO_THROW((void)parse_scene(scene(same, R"([{"type": "gravitation", "G": 1, "softening": 0.1}])"), "ok.json"));
}

TEST(SceneErrors, EveryParticlePinned) {
  expect_rejected(
      scene(R"([{"mass": 1, "position": [0, 0, 0], "pinned": true},
                            {"mass": 1, "position": [1, 0, 0], "pinned": true}])"),
      {"bad.json: /particles: every one of the 2 particles is pinned", "expected at least one free particle"});
  expect_rejected(
      R"({"schema_version": 1, "mesh": {"file": "square.obj", "mass": 1, "k": 1, "pinned": {"highest": 4}}})",
      {"bad.json: /mesh/pinned: every one of the 4 particles is pinned"});
}

TEST(SceneErrors, PinnedParticleMustNotMove) {
  expect_rejected(
      scene(R"([{"mass": 1, "position": [0, 0, 0], "velocity": [0, 1, 0], "pinned": true},
                            {"mass": 1, "position": [1, 0, 0]}])"),
      {"/particles/0/velocity: a pinned particle never moves: expected velocity [0, 0, 0], found (0, 1, 0)"});
}

TEST(SceneErrors, LadderMustDivideTheOutputInterval) {
  expect_rejected(R"({"schema_version": 1, "particles": [{"mass": 1, "position": [0, 0, 0]}],
                      "run": {"output_interval": 0.1, "dt_max": 0.03}})",
                  {"/run/dt_max: expected a dt_max that divides output_interval (0.1) exactly", "found 0.03"});
}

TEST(SceneErrors, ClosedFormMustStartAtTheInitialState) {
  expect_rejected(
      scene(R"([{"mass": 1, "position": [0, 0, 0]}])", R"([{"type": "uniform-gravity"}])")
          .insert(1, R"("closed_form": {"kind": "projectile", "particle": 0, "g": [0, -9.81, 0], "m": 1, "c": 0,
                                            "x0": [0, 1, 0], "v0": [0, 0, 0]}, )"),
      {"/closed_form: at t0 the closed form puts particle 0 at x = (0, 1, 0)", "expected the scene's initial"});
  expect_rejected(scene(R"([{"mass": 1, "position": [0, 0, 0]}])").insert(1, R"("closed_form": {"kind": "spring"}, )"),
                  {"/closed_form/kind: unknown value 'spring'", "expected one of: \"oscillator\""});
}

// Seen reading the reader for fuzz/scene_reader_fuzz.cpp, and reproduced by
// it: a closed form whose own checks fail (here an orbit that is not bound)
// threw std::invalid_argument out of the reader.
TEST(SceneErrors, ClosedFormThatCannotBeEvaluated) {
  const std::string two = R"([{"mass": 0.5, "position": [-0.5, 0, 0], "velocity": [0, -5, 0]},
                              {"mass": 0.5, "position": [0.5, 0, 0], "velocity": [0, 5, 0]}])";
  expect_rejected(scene(two, R"([{"type": "gravitation", "G": 1}])")
                      .insert(1, R"("closed_form": {"kind": "kepler", "bodies": [0, 1], "mu": 1, "q0": [1, 0, 0],
                                                    "v0": [0, 10, 0]}, )"),
                  {"bad.json: /closed_form: the closed form cannot be evaluated: KeplerOrbit: the orbit is not "
                   "elliptic (energy >= 0)"});
}

TEST(SceneErrors, BadMeshesNameTheObjFileAndLine) {
  expect_rejected(R"({"schema_version": 1, "mesh": {"file": "bad_index.obj", "mass": 1, "k": 1}})",
                  {"bad_index.obj:7: face vertex index: expected an integer in [1, 4]", "found '9'",
                   "(the mesh of bad.json /mesh/file)"});
  expect_rejected(R"({"schema_version": 1, "mesh": {"file": "missing.obj", "mass": 1, "k": 1}})",
                  {"missing.obj: cannot open the mesh file"});
  expect_rejected(
      R"({"schema_version": 1, "mesh": {"file": "square.obj", "mass": 1, "k": 1, "pinned": [7]}})",
      {"/mesh/pinned/0: expected a mesh vertex index (0-based) (an integer in [0, 4)), found the number 7"});
  expect_rejected(R"({"schema_version": 1, "mesh": {"file": "square.obj", "mass": 0, "k": 1}})",
                  {"/mesh/mass: expected a finite number > 0"});
}

// Six particles: a 3 x 2 grid of spacing 1.
const std::string kSix = R"([{"mass": 1, "position": [0, 0, 0]}, {"mass": 1, "position": [1, 0, 0]},
  {"mass": 1, "position": [2, 0, 0]}, {"mass": 1, "position": [0, 1, 0]}, {"mass": 1, "position": [1, 1, 0]},
  {"mass": 1, "position": [2, 1, 0]}])";

std::string grid(const std::string& nx, const std::string& ny, const std::string& families) {
  return R"([{"type": "grid-springs", "nx": )" + nx + R"(, "ny": )" + ny + R"(, "families": )" + families + "}]";
}

TEST(SceneErrors, GridSpringsSizes) {
  expect_rejected(scene(kSix, grid("0", "2", "[]")),
                  {"/forces/0/nx: expected an integer in [1, 6] (at most the particle count), found the number 0"});
  expect_rejected(scene(kSix, grid("3", "2.5", "[]")), {"/forces/0/ny: expected an integer in [1, 6]", "2.5"});
  expect_rejected(
      scene(kSix, grid("3", "3", "[]")),
      {"/forces/0/ny: a 3 x 3 grid needs 9 particles, the scene has 6: expected nx ny <= the particle count"});
  expect_rejected(scene(kSix, R"([{"type": "grid-springs", "nx": 3, "families": []}])"),
                  {"/forces/0: missing required key 'ny'"});
  expect_rejected(scene(kSix, R"([{"type": "grid-springs", "nx": 3, "ny": 2, "familes": []}])"),
                  {"/forces/0/familes: unknown key 'familes'; did you mean 'families'?"});
  expect_rejected(scene(kSix, grid("3", "2", "{}")), {"/forces/0/families: expected an array, found an object"});
  expect_rejected(scene(kSix, R"([{"type": "grid-sprngs"}])"),
                  {"/forces/0/type: unknown value 'grid-sprngs'; did you mean 'grid-springs'?"});
}

TEST(SceneErrors, GridSpringFamilies) {
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0, 0], "k": 1}])")),
                  {"/forces/0/families/0/offset: expected an array of 2 integers [di, dj], found an array of 3"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0.5], "k": 1}])")),
                  {"/forces/0/families/0/offset: expected an array of 2 integers [di, dj]"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [-1, 0], "k": 1}])")),
                  {"/forces/0/families/0/offset: offset [-1, 0]: expected dj > 0, or dj = 0 and di > 0"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0], "k": 1}, {"offset": [0, 2], "k": 1}])")),
                  {"/forces/0/families/1/offset: offset [0, 2]: expected |di| < nx = 3 and dj < ny = 2"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0]}])")),
                  {"/forces/0/families/0: missing required key 'k'"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0], "k": -1}])")),
                  {"/forces/0/families/0/k: expected a finite number >= 0, found the number -1"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0], "k": 1, "nu": -0.5}])")),
                  {"/forces/0/families/0/nu: expected a finite number >= 0, found the number -0.5"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0], "k": 1, "rest": 1}])")),
                  {"/forces/0/families/0/rest: unknown key 'rest'", "expected one of: offset, k, nu, rest_length"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [1, 0], "k": 1, "rest_length": -1}])")),
                  {"/forces/0/families/0/rest_length: expected a finite number >= 0"});
}

// Seen reading the reader for fuzz/scene_reader_fuzz.cpp, and reproduced by
// it (UBSan): an offset of -2^63 passed the range check (|di| overflowed)
// and its negation was undefined behaviour; one above 2^63 - 1 was read as
// a wrapped-around negative offset.
TEST(SceneErrors, GridSpringOffsetsBeyondALongLong) {
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [-9223372036854775808, 1], "k": 1}])")),
                  {"/forces/0/families/0/offset: offset [-9223372036854775808, 1]: expected |di| < nx = 3"});
  expect_rejected(scene(kSix, grid("3", "2", R"([{"offset": [18446744073709551615, 1], "k": 1}])")),
                  {"/forces/0/families/0/offset/0: expected an integer below 2^63, found the number "
                   "18446744073709551615"});
}

// Seen reading the reader for fuzz/scene_reader_fuzz.cpp, and reproduced by
// it: ends whose distance overflows gave an infinite default rest length
// (std::invalid_argument from the spring network; a grid kept it silently)
// and a non-finite force.
TEST(SceneErrors, SpringEndsTooFarApart) {
  const std::string far = R"([{"mass": 1, "position": [0, 0, 0]}, {"mass": 1, "position": [1e200, 0, 0]}])";
  expect_rejected(scene(far, springs(R"({"i": 0, "j": 1, "k": 1})")),
                  {"/forces/0/springs/0: particles 0 and 1, at (0, 0, 0) and (1e+200, 0, 0), are too far apart for a "
                   "spring: their distance overflows a double; expected ends less than 1e154 apart"});
  expect_rejected(scene(far, springs(R"({"i": 0, "j": 1, "k": 1, "rest_length": 1})")),
                  {"/forces/0/springs/0: particles 0 and 1", "too far apart"});
  expect_rejected(scene(far, grid("2", "1", R"([{"offset": [1, 0], "k": 1}])")),
                  {"/forces/0/families/0: particles 0 and 1, at (0, 0, 0) and (1e+200, 0, 0), are too far apart"});
}

TEST(SceneErrors, GridSpringsWithCoincidentEnds) {
  std::string six = kSix;
  six.replace(six.find("[1, 1, 0]"), 9, "[0, 1, 0]");  // particle 4 onto particle 3
  expect_rejected(
      scene(six, grid("3", "2", R"([{"offset": [1, 0], "k": 1}])")),
      {"/forces/0/families/0: particles 3 and 4 coincide at (0, 1, 0)", "expected distinct initial positions"});
  // A family that does not join them is fine.
  EXPECT_NO_THROW((void)parse_scene(scene(six, grid("3", "2", R"([{"offset": [0, 1], "k": 1}])")), "ok.json"));
  // Distinct, but so close that their distance rounds to 0, as "springs" rejects them.
  six = kSix;
  six.replace(six.find("[1, 1, 0]"), 9, "[1e-200, 1, 0]");
  expect_rejected(scene(six, grid("3", "2", R"([{"offset": [1, 0], "k": 1}])")),
                  {"/forces/0/families/0: particles 3 and 4 coincide at (0, 1, 0)"});
}

TEST(SceneErrors, MissingSceneFile) {
  try {
    (void)read_scene(std::string(ODEVAL_PROBLEMS_TEST_DATA) + "/no-such-scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-scene.json: cannot open the scene file"), std::string::npos);
  }
}

}  // namespace
}  // namespace odeval

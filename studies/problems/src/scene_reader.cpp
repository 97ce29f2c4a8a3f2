#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>
#include <odeval/problems/scene.hpp>

#include <odeval/core/number_text.hpp>
#include "scene_parts.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace odeval {

using json_input::Node;
using json_input::parse_json;

namespace {

using detail::SceneParticles;
using json_input::Node;
using json_input::parse_json;
using nlohmann::json;

[[noreturn]] void raise_scene_error(const std::string& message) { throw SceneError(message); }

RunSettings read_run(const Node& node) {
  node.expect_object(
      {"t_end", "output_interval", "dt_max", "levels", "drift_t_end", "drift_dt", "drift_position_error"});
  RunSettings run;
  if (const auto n = node.find("t_end")) run.t_end = n->positive();
  if (const auto n = node.find("output_interval")) run.output_interval = n->positive();
  if (const auto n = node.find("dt_max")) run.dt_max = n->positive();
  if (const auto n = node.find("levels")) {
    const long long levels = n->integer();
    if (levels < 1 || levels > 40) n->fail_expected("an integer in [1, 40]");
    run.levels = static_cast<int>(levels);
  }
  if (const auto n = node.find("drift_t_end")) run.drift_t_end = n->positive();
  if (const auto n = node.find("drift_dt")) run.drift_dt = n->positive();
  if (const auto n = node.find("drift_position_error")) run.drift_position_error = n->boolean();
  // The studies sample every dt of the ladder at the same output times.
  if (std::fmod(run.output_interval, run.dt_max) != 0) {
    (node.find("dt_max") ? *node.find("dt_max") : node)
        .fail("expected a dt_max that divides output_interval (" + number_text(run.output_interval) +
              ") exactly in binary floating point, found " + number_text(run.dt_max) +
              " (output_interval / 2^j always does)");
  }
  return run;
}

Scales read_scales(const Node& node) {
  node.expect_object({"length", "velocity", "time", "energy", "momentum", "angular_momentum"});
  Scales s;
  const auto read = [&node](std::string_view key, Real& field) {
    if (const auto n = node.find(key)) field = n->positive();
  };
  read("length", s.length);
  read("velocity", s.velocity);
  read("time", s.time);
  read("energy", s.energy);
  read("momentum", s.momentum);
  read("angular_momentum", s.angular_momentum);
  return s;
}

// What the exact flow conserves, by default from the forces: no damping,
// drag or drive conserves energy; no pin, gravity field, drag or drive
// conserves momentum and angular momentum (the other forces act in pairs
// along the line between the particles).
void derive_conservation(Problem& p) {
  p.conserves_energy = !p.system.velocity_dependent() && !p.system.time_dependent();
  bool external = p.system.pinned_count() > 0 || p.system.time_dependent();
  for (const auto& f : p.system.forces()) {
    if (const auto* g = dynamic_cast<const UniformGravity*>(f.get())) external = external || !g->g().isZero(0);
    if (const auto* d = dynamic_cast<const LinearDrag*>(f.get())) external = external || d->coefficient() != 0;
  }
  p.conserves_momentum = !external;
  p.conserves_angular_momentum = !external;
}

void read_conservation(const Node& node, Problem& p) {
  node.expect_object({"energy", "momentum", "angular_momentum"});
  if (const auto n = node.find("energy")) p.conserves_energy = n->boolean();
  if (const auto n = node.find("momentum")) p.conserves_momentum = n->boolean();
  if (const auto n = node.find("angular_momentum")) p.conserves_angular_momentum = n->boolean();
}

// A closed form that does not start where the scene does is a mistake in
// the scene: catch it here rather than as a huge error in a study.
void check_closed_form(const Node& node, const Problem& p) {
  State at_t0;
  try {
    at_t0 = p.exact(p.t0);
  } catch (const std::invalid_argument& e) {
    // The closed forms check their own parameters (a Kepler orbit must be
    // bound, an oscillator's mass positive, ...).
    node.fail(std::string("the closed form cannot be evaluated: ") + e.what());
  }
  for (Index i = 0; i < p.initial.size(); ++i) {
    const Vec3 x = p.initial.x().col(i);
    const Vec3 v = p.initial.v().col(i);
    const bool close = (at_t0.x().col(i) - x).norm() <= 1e-9 * (p.scales.length + x.norm()) &&
                       (at_t0.v().col(i) - v).norm() <= 1e-9 * (p.scales.velocity + v.norm());
    if (!close) {
      node.fail("at t0 the closed form puts particle " + std::to_string(i) +
                " at x = " + detail::point_text(at_t0.x().col(i)) + ", v = " + detail::point_text(at_t0.v().col(i)) +
                "; expected the scene's initial x = " + detail::point_text(x) + ", v = " + detail::point_text(v));
    }
  }
}

}  // namespace

Problem parse_scene(std::string_view text, std::string_view source_name, const std::filesystem::path& base_directory,
                    const MeshReader& mesh_reader) {
  const json doc = parse_json(text, source_name, raise_scene_error);
  const Node root(doc, source_name, "", raise_scene_error);
  root.expect_object({"schema_version", "name", "description", "t0", "particles", "mesh", "forces", "run", "scales",
                      "stiffness", "conserves", "max_frequency", "closed_form"});
  const Node version = root.at("schema_version");
  if (!version.value().is_number_integer() || version.integer() != kSceneSchemaVersion) {
    version.fail_expected(std::to_string(kSceneSchemaVersion));
  }

  SceneParticles particles;
  if (!root.has("particles") && !root.has("mesh")) {
    root.fail("missing required key 'particles' (expected an array of particles, or a \"mesh\")");
  }
  if (const auto list = root.find("particles")) read_particles(*list, particles);
  std::shared_ptr<const Force> mesh_springs;
  if (const auto mesh = root.find("mesh")) {
    mesh_springs = detail::read_mesh(*mesh, base_directory, mesh_reader, particles);
  }
  const Node where_particles = root.find("particles") ? root.at("particles") : root.at("mesh");
  if (particles.size() == 0) where_particles.fail("expected at least one particle, found none");
  if (std::find(particles.pinned.begin(), particles.pinned.end(), false) == particles.pinned.end()) {
    const bool mesh_pins = root.find("mesh") && root.at("mesh").has("pinned");
    (mesh_pins ? root.at("mesh").at("pinned") : where_particles)
        .fail("every one of the " + std::to_string(particles.size()) +
              " particles is pinned, so nothing can move: expected at least one free particle");
  }

  Problem p;
  p.name = root.find("name") ? root.at("name").string() : std::filesystem::path(source_name).stem().string();
  p.description = root.find("description") ? root.at("description").string() : std::string();
  p.t0 = root.find("t0") ? root.at("t0").finite() : Real{0};
  VectorX masses(particles.size());
  p.initial = State(particles.size());
  for (Index i = 0; i < particles.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    masses[i] = particles.mass[k];
    p.initial.x().col(i) = particles.position[k];
    p.initial.v().col(i) = particles.velocity[k];
  }
  p.system = ParticleSystem(masses, particles.pinned);
  if (const auto forces = root.find("forces")) {
    for (std::size_t k = 0; k < forces->size(); ++k) p.system.add(detail::read_force((*forces)[k], particles));
  }
  if (mesh_springs) p.system.add(mesh_springs);

  if (const auto n = root.find("run")) p.run = read_run(*n);
  if (const auto n = root.find("scales")) p.scales = read_scales(*n);
  if (const auto n = root.find("stiffness")) {
    p.stiffness = n->choice({"nonstiff", "stiff"}) == "stiff" ? Stiffness::stiff : Stiffness::nonstiff;
  }
  derive_conservation(p);
  if (const auto n = root.find("conserves")) read_conservation(*n, p);
  if (const auto n = root.find("max_frequency"); n && !n->value().is_null()) p.max_frequency = n->positive();
  if (const auto n = root.find("closed_form")) {
    p.closed_form = detail::read_closed_form(*n, particles.size());
    p.exact = make_exact_solution(*p.closed_form, p.system, p.initial, p.t0);
    check_closed_form(*n, p);
  }
  return p;
}

Problem read_scene(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(), file.parent_path());
}

}  // namespace odeval

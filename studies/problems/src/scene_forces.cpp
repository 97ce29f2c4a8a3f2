#include <odeval/core/forces/driven.hpp>
#include <odeval/core/forces/gravitation.hpp>
#include <odeval/core/forces/linear_drag.hpp>
#include <odeval/core/forces/springs.hpp>
#include <odeval/core/forces/uniform_gravity.hpp>

#include "scene_parts.hpp"

#include <cmath>
#include <stdexcept>

namespace odeval::detail {

using json_input::Node;

namespace {

using nlohmann::ordered_json;

ordered_json vec3_json(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

std::shared_ptr<const Force> read_springs(const Node& force, const SceneParticles& particles) {
  force.expect_object({"type", "springs"});
  const Node list = force.at("springs");
  std::vector<Spring> springs;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Node s = list[k];
    s.expect_object({"i", "j", "k", "rest_length", "nu"});
    const Index i = s.at("i").index(particles.size());
    const Index j = s.at("j").index(particles.size());
    if (i == j) s.at("j").fail("both ends are particle " + std::to_string(i) + ": expected two distinct particles");
    const Real stiffness = s.at("k").non_negative();
    const Real damping = s.find("nu") ? s.at("nu").non_negative() : Real{0};
    const Real length = spring_length(s, particles.position[static_cast<std::size_t>(i)],
                                      particles.position[static_cast<std::size_t>(j)], i, j);
    const auto rest_node = s.find("rest_length");
    const Real rest = rest_node ? rest_node->non_negative() : length;
    // The force's direction d / |d| is undefined where the ends coincide.
    if (length == 0) {
      s.fail("particles " + std::to_string(i) + " and " + std::to_string(j) + " coincide at " +
             point_text(particles.position[static_cast<std::size_t>(i)]) + " (rest length " +
             (rest == 0 ? std::string("0") : std::string("> 0")) +
             "): the spring's direction is undefined; expected distinct initial positions");
    }
    springs.push_back({i, j, stiffness, rest, damping});
  }
  return std::make_shared<SpringNetwork>(std::move(springs), particles.size());
}

std::shared_ptr<const Force> read_gravitation(const Node& force, const SceneParticles& particles) {
  force.expect_object({"type", "G", "softening"});
  const Real G = force.find("G") ? force.at("G").positive() : Gravitation::kSI;
  const Real softening = force.find("softening") ? force.at("softening").non_negative() : Real{0};
  if (softening == 0) {
    for (std::size_t a = 0; a < particles.position.size(); ++a) {
      for (std::size_t b = a + 1; b < particles.position.size(); ++b) {
        if (particles.position[a] == particles.position[b]) {
          force.fail("particles " + std::to_string(a) + " and " + std::to_string(b) + " coincide at " +
                     point_text(particles.position[a]) +
                     ": unsoftened gravitation is singular there; expected distinct positions or softening > 0");
        }
      }
    }
  }
  return std::make_shared<Gravitation>(G, softening);
}

std::shared_ptr<const Force> read_uniform_gravity(const Node& force) {
  force.expect_object({"type", "g"});
  return std::make_shared<UniformGravity>(force.find("g") ? force.at("g").vec3() : UniformGravity::standard());
}

std::shared_ptr<const Force> read_drag(const Node& force) {
  force.expect_object({"type", "c"});
  return std::make_shared<LinearDrag>(force.at("c").non_negative());
}

// F cos(W t + phi) on each listed particle.
std::shared_ptr<const Force> read_driven(const Node& force, const SceneParticles& particles) {
  force.expect_object({"type", "particles", "F", "W", "phi"});
  const Node list = force.at("particles");
  if (!list.value().is_array() || list.size() == 0) list.fail_expected("a non-empty array of particle indices");
  std::vector<Index> driven;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Index i = list[k].index(particles.size());
    for (Index earlier : driven) {
      if (earlier == i) list[k].fail("particle " + std::to_string(i) + " is listed twice; expected distinct particles");
    }
    driven.push_back(i);
  }
  const Vec3 amplitude = force.at("F").vec3();
  const Real frequency = force.at("W").non_negative();
  const Real phase = force.find("phi") ? force.at("phi").finite() : Real{0};
  return std::make_shared<DrivenForce>(std::move(driven), amplitude, frequency, phase, particles.size());
}

}  // namespace

Real spring_length(const Node& node, const Vec3& a, const Vec3& b, Index i, Index j, std::string_view what) {
  const Real length = (b - a).norm();
  if (!std::isfinite(length)) {
    node.fail(std::string(what) + " " + std::to_string(i) + " and " + std::to_string(j) + ", at " + point_text(a) +
              " and " + point_text(b) +
              ", are too far apart for a spring: their distance overflows a double; expected ends less than 1e154 "
              "apart");
  }
  return length;
}

std::shared_ptr<const Force> read_force(const Node& force, const SceneParticles& particles) {
  if (!force.value().is_object()) force.fail_expected("an object with a \"type\"");
  const std::string type =
      force.at("type").choice({"uniform-gravity", "gravitation", "springs", "grid-springs", "drag", "driven"});
  if (type == "uniform-gravity") return read_uniform_gravity(force);
  if (type == "gravitation") return read_gravitation(force, particles);
  if (type == "springs") return read_springs(force, particles);
  if (type == "grid-springs") return read_grid_springs(force, particles);
  if (type == "driven") return read_driven(force, particles);
  return read_drag(force);
}

ordered_json force_json(const Force& force) {
  if (const auto* g = dynamic_cast<const UniformGravity*>(&force)) {
    return {{"type", "uniform-gravity"}, {"g", vec3_json(g->g())}};
  }
  if (const auto* g = dynamic_cast<const Gravitation*>(&force)) {
    return {{"type", "gravitation"}, {"G", g->G()}, {"softening", g->softening()}};
  }
  if (const auto* d = dynamic_cast<const LinearDrag*>(&force)) {
    return {{"type", "drag"}, {"c", d->coefficient()}};
  }
  if (const auto* d = dynamic_cast<const DrivenForce*>(&force)) {
    return {{"type", "driven"},
            {"particles", d->driven()},
            {"F", vec3_json(d->amplitude())},
            {"W", d->frequency()},
            {"phi", d->phase()}};
  }
  if (const auto* n = dynamic_cast<const SpringNetwork*>(&force)) {
    ordered_json list = ordered_json::array();
    for (const Spring& s : n->springs()) {
      list.push_back({{"i", s.i}, {"j", s.j}, {"k", s.stiffness}, {"rest_length", s.rest_length}, {"nu", s.damping}});
    }
    return {{"type", "springs"}, {"springs", std::move(list)}};
  }
  if (const auto* grid = dynamic_cast<const GridSprings*>(&force)) return grid_springs_json(*grid);
  throw std::invalid_argument(
      "cannot write the force '" + force.describe() +
      "' to a scene: expected uniform gravity, gravitation, springs, grid springs, drag or driven");
}

}  // namespace odeval::detail

#include <odeval/core/number_text.hpp>
#include "scene_parts.hpp"

namespace odeval::detail {

using json_input::Node;

std::string point_text(const Vec3& p) { return vector_text(p); }

void read_particles(const Node& particles, SceneParticles& out) {
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Node p = particles[k];
    p.expect_object({"name", "mass", "position", "velocity", "pinned"});
    if (const auto name = p.find("name")) (void)name->string();  // a label for people; not used
    const Real mass = p.at("mass").positive();
    const Vec3 x = p.at("position").vec3();
    const auto v_node = p.find("velocity");
    const Vec3 v = v_node ? v_node->vec3() : Vec3::Zero();
    const bool pinned = p.find("pinned") ? p.at("pinned").boolean() : false;
    if (pinned && !v.isZero(0)) {
      v_node->fail("a pinned particle never moves: expected velocity [0, 0, 0], found " + point_text(v));
    }
    out.mass.push_back(mass);
    out.pinned.push_back(pinned);
    out.position.push_back(x);
    out.velocity.push_back(v);
  }
}

}  // namespace odeval::detail

#include "scene_parts.hpp"

#include <cmath>
#include <type_traits>

namespace odeval::detail {

using json_input::Node;

namespace {

using nlohmann::ordered_json;

ordered_json vec3_json(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

OscillatorMapping read_oscillator(const Node& f, Index particles) {
  f.expect_object({"kind", "particle", "k", "m", "c", "xi0", "v0", "equilibrium", "direction"});
  OscillatorMapping m;
  m.particle = f.at("particle").index(particles);
  m.oscillator.k = f.at("k").positive();
  m.oscillator.m = f.at("m").positive();
  m.oscillator.c = f.at("c").non_negative();
  m.oscillator.xi0 = f.at("xi0").finite();
  m.oscillator.v0 = f.at("v0").finite();
  m.equilibrium = f.at("equilibrium").vec3();
  m.direction = f.at("direction").vec3();
  if (std::abs(m.direction.norm() - 1) > 1e-12) {
    f.at("direction").fail("expected a unit vector, found one of length " + std::to_string(m.direction.norm()));
  }
  return m;
}

DrivenOscillatorMapping read_driven_oscillator(const Node& f, Index particles) {
  f.expect_object({"kind", "particle", "k", "m", "c", "F", "W", "phi", "xi0", "v0", "equilibrium", "direction"});
  DrivenOscillatorMapping m;
  m.particle = f.at("particle").index(particles);
  m.oscillator.k = f.at("k").positive();
  m.oscillator.m = f.at("m").positive();
  m.oscillator.c = f.at("c").non_negative();
  m.oscillator.F = f.at("F").finite();
  m.oscillator.W = f.at("W").non_negative();
  m.oscillator.phi = f.find("phi") ? f.at("phi").finite() : Real{0};
  m.oscillator.xi0 = f.at("xi0").finite();
  m.oscillator.v0 = f.at("v0").finite();
  m.equilibrium = f.at("equilibrium").vec3();
  m.direction = f.at("direction").vec3();
  if (std::abs(m.direction.norm() - 1) > 1e-12) {
    f.at("direction").fail("expected a unit vector, found one of length " + std::to_string(m.direction.norm()));
  }
  if (m.oscillator.c == 0 && m.oscillator.k == m.oscillator.m * m.oscillator.W * m.oscillator.W) {
    f.at("W").fail(
        "undamped and driven at resonance (k = m W^2): the motion grows without bound; expected W != "
        "sqrt(k / m) or c > 0");
  }
  return m;
}

ProjectileMapping read_projectile(const Node& f, Index particles) {
  f.expect_object({"kind", "particle", "g", "m", "c", "x0", "v0"});
  ProjectileMapping m;
  m.particle = f.at("particle").index(particles);
  m.projectile.g = f.at("g").vec3();
  m.projectile.m = f.at("m").positive();
  m.projectile.c = f.at("c").non_negative();
  m.projectile.x0 = f.at("x0").vec3();
  m.projectile.v0 = f.at("v0").vec3();
  return m;
}

KeplerMapping read_kepler(const Node& f, Index particles) {
  f.expect_object({"kind", "bodies", "mu", "q0", "v0", "centre", "centre_velocity"});
  KeplerMapping m;
  const Node bodies = f.at("bodies");
  if (bodies.size() != 2) bodies.fail_expected("an array of 2 particle indices [first, second]");
  m.first = bodies[0].index(particles);
  m.second = bodies[1].index(particles);
  if (m.first == m.second)
    bodies.fail("expected two distinct bodies, found particle " + std::to_string(m.first) + " twice");
  m.orbit.mu = f.at("mu").positive();
  m.orbit.q0 = f.at("q0").vec3();
  if (m.orbit.q0.isZero(0)) f.at("q0").fail("expected a non-zero relative position, found [0, 0, 0]");
  m.orbit.v0 = f.at("v0").vec3();
  m.centre = f.find("centre") ? f.at("centre").vec3() : Vec3::Zero();
  m.centre_velocity = f.find("centre_velocity") ? f.at("centre_velocity").vec3() : Vec3::Zero();
  return m;
}

}  // namespace

ClosedForm read_closed_form(const Node& form, Index particles) {
  if (!form.value().is_object()) form.fail_expected("an object with a \"kind\"");
  const std::string kind = form.at("kind").choice({"oscillator", "driven-oscillator", "projectile", "kepler"});
  if (kind == "oscillator") return read_oscillator(form, particles);
  if (kind == "driven-oscillator") return read_driven_oscillator(form, particles);
  if (kind == "projectile") return read_projectile(form, particles);
  return read_kepler(form, particles);
}

ordered_json closed_form_json(const ClosedForm& form) {
  ordered_json out = {{"kind", closed_form_kind(form)}};
  std::visit(
      [&out](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, OscillatorMapping>) {
          out["particle"] = m.particle;
          out["k"] = m.oscillator.k;
          out["m"] = m.oscillator.m;
          out["c"] = m.oscillator.c;
          out["xi0"] = m.oscillator.xi0;
          out["v0"] = m.oscillator.v0;
          out["equilibrium"] = vec3_json(m.equilibrium);
          out["direction"] = vec3_json(m.direction);
        } else if constexpr (std::is_same_v<T, DrivenOscillatorMapping>) {
          out["particle"] = m.particle;
          out["k"] = m.oscillator.k;
          out["m"] = m.oscillator.m;
          out["c"] = m.oscillator.c;
          out["F"] = m.oscillator.F;
          out["W"] = m.oscillator.W;
          out["phi"] = m.oscillator.phi;
          out["xi0"] = m.oscillator.xi0;
          out["v0"] = m.oscillator.v0;
          out["equilibrium"] = vec3_json(m.equilibrium);
          out["direction"] = vec3_json(m.direction);
        } else if constexpr (std::is_same_v<T, ProjectileMapping>) {
          out["particle"] = m.particle;
          out["g"] = vec3_json(m.projectile.g);
          out["m"] = m.projectile.m;
          out["c"] = m.projectile.c;
          out["x0"] = vec3_json(m.projectile.x0);
          out["v0"] = vec3_json(m.projectile.v0);
        } else {
          out["bodies"] = ordered_json::array({m.first, m.second});
          out["mu"] = m.orbit.mu;
          out["q0"] = vec3_json(m.orbit.q0);
          out["v0"] = vec3_json(m.orbit.v0);
          out["centre"] = vec3_json(m.centre);
          out["centre_velocity"] = vec3_json(m.centre_velocity);
        }
      },
      form);
  return out;
}

}  // namespace odeval::detail

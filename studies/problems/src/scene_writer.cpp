#include <odeval/problems/scene.hpp>

#include "scene_parts.hpp"

namespace odeval {

namespace {

using nlohmann::ordered_json;

constexpr std::size_t kLineWidth = 100;

ordered_json vec3_json(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

// One line: {"key": value, ...} and [a, b, ...]. nlohmann writes each double
// in its shortest round-trip form, so the text reads back bit for bit.
std::string flat(const ordered_json& v) {
  if (v.is_object()) {
    std::string out = "{";
    for (const auto& item : v.items()) {
      if (out.size() > 1) out += ", ";
      out += ordered_json(item.key()).dump() + ": " + flat(item.value());
    }
    return out + "}";
  }
  if (v.is_array()) {
    std::string out = "[";
    for (const auto& item : v) {
      if (out.size() > 1) out += ", ";
      out += flat(item);
    }
    return out + "]";
  }
  return v.dump();
}

// A value that fits on its line stays on one line; a larger one is spread
// one member per line, so particles and springs read one per line.
void emit(std::string& out, const ordered_json& v, std::size_t indent) {
  const std::string one_line = flat(v);
  if (!(v.is_object() || v.is_array()) || v.empty() || indent + one_line.size() <= kLineWidth) {
    out += one_line;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (const auto& item : v.items()) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    if (v.is_object()) out += ordered_json(item.key()).dump() + ": ";
    emit(out, item.value(), indent + 2);
  }
  out += '\n';
  out.append(indent, ' ');
  out += v.is_object() ? '}' : ']';
}

}  // namespace

std::string write_scene(const Problem& p) {
  ordered_json scene;
  scene["schema_version"] = kSceneSchemaVersion;
  scene["name"] = p.name;
  scene["description"] = p.description;
  scene["t0"] = p.t0;
  scene["run"] = {{"t_end", p.run.t_end},
                  {"output_interval", p.run.output_interval},
                  {"dt_max", p.run.dt_max},
                  {"levels", p.run.levels},
                  {"drift_t_end", p.run.drift_t_end},
                  {"drift_dt", p.run.drift_dt},
                  {"drift_position_error", p.run.drift_position_error}};
  scene["scales"] = {{"length", p.scales.length},     {"velocity", p.scales.velocity},
                     {"time", p.scales.time},         {"energy", p.scales.energy},
                     {"momentum", p.scales.momentum}, {"angular_momentum", p.scales.angular_momentum}};
  scene["stiffness"] = p.stiffness == Stiffness::stiff ? "stiff" : "nonstiff";
  scene["conserves"] = {{"energy", p.conserves_energy},
                        {"momentum", p.conserves_momentum},
                        {"angular_momentum", p.conserves_angular_momentum}};
  if (p.max_frequency) scene["max_frequency"] = *p.max_frequency;
  if (p.closed_form) scene["closed_form"] = detail::closed_form_json(*p.closed_form);
  ordered_json particles = ordered_json::array();
  for (Index i = 0; i < p.system.size(); ++i) {
    ordered_json particle = {{"mass", p.system.masses()[i]},
                             {"position", vec3_json(p.initial.x().col(i))},
                             {"velocity", vec3_json(p.initial.v().col(i))}};
    if (p.system.pinned(i)) particle["pinned"] = true;
    particles.push_back(std::move(particle));
  }
  scene["particles"] = std::move(particles);
  ordered_json forces = ordered_json::array();
  for (const auto& f : p.system.forces()) forces.push_back(detail::force_json(*f));
  scene["forces"] = std::move(forces);

  std::string out;
  emit(out, scene, 0);
  return out + "\n";
}

}  // namespace odeval

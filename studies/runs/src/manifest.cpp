#include <odeval/runs/manifest.hpp>

#include <cmath>

namespace odeval::runs {

using execution::IntegratorChoice;
using output::git_revision;
using output::library_versions;
using references::ProblemReference;

namespace {

nlohmann::json describe(const Problem& p) {
  nlohmann::json forces = nlohmann::json::array();
  for (const auto& f : p.system.forces()) forces.push_back(f->describe());
  return {{"name", p.name},
          {"description", p.description},
          {"particles", p.system.size()},
          {"pinned", p.system.pinned_count()},
          {"forces", forces},
          {"t0", p.t0},
          {"scales",
           {{"length", p.scales.length},
            {"velocity", p.scales.velocity},
            {"time", p.scales.time},
            {"energy", p.scales.energy},
            {"momentum", p.scales.momentum},
            {"angular_momentum", p.scales.angular_momentum}}},
          {"run",
           {{"t_end", p.run.t_end},
            {"output_interval", p.run.output_interval},
            {"dt_max", p.run.dt_max},
            {"levels", p.run.levels},
            {"drift_t_end", p.run.drift_t_end},
            {"drift_dt", p.run.drift_dt}}},
          {"closed_form", static_cast<bool>(p.exact)}};
}

}  // namespace

namespace {

nlohmann::json describe_reference(const ProblemReference& r) {
  return {{"problem", r.problem},
          {"outputs", r.times.size()},
          {"reference", r.name},
          {"settings", r.settings},
          {"error_position", r.error.measured() ? nlohmann::json(r.error.position) : nlohmann::json()},
          {"error_velocity", r.error.measured() ? nlohmann::json(r.error.velocity) : nlohmann::json()},
          {"error_method", r.error.method},
          {"solve_seconds", r.solve_seconds},
          {"error_seconds", r.error.seconds},
          {"failure", r.failure}};
}

}  // namespace

nlohmann::json describe_references(const std::vector<ProblemReference>& references) {
  nlohmann::json out = nlohmann::json::array();
  for (const ProblemReference& r : references) out.push_back(describe_reference(r));
  return out;
}

nlohmann::json describe_references(const std::vector<std::shared_ptr<const ProblemReference>>& references) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : references) out.push_back(describe_reference(*r));
  return out;
}

nlohmann::json make_manifest(const std::vector<Problem>& problems, const std::vector<IntegratorChoice>& integrators,
                             const std::string& command_line) {
  nlohmann::json ps = nlohmann::json::array();
  for (const auto& p : problems) ps.push_back(describe(p));
  nlohmann::json is = nlohmann::json::array();
  for (const auto& i : integrators) {
    const IntegratorTraits t = i.make()->traits();
    is.push_back({{"name", i.name},
                  {"order", t.order},
                  {"order_velocity_dependent", t.order_velocity_dependent},
                  {"symplectic", t.symplectic}});
  }
  return {{"tool", "odeval"},
          {"git_revision", git_revision()},
          {"libraries", library_versions()},
          {"compiler", std::string(__VERSION__)},
          {"command_line", command_line},
          {"problems", ps},
          {"integrators", is},
          {"references", reference_names()}};
}

}  // namespace odeval::runs

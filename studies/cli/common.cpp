#include "common.hpp"

#include <odeval/problems/scene.hpp>
#include <odeval/studies/parallel.hpp>
#include <odeval/studies/progress.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace odeval::cli {

void Selection::add_options(CLI::App& app, bool with_integrators) {
  app.add_option("--problem,-p", problems, "Built-in problem (repeatable); see `odeval list`");
  app.add_option("--scene", scenes, "Scene file (JSON) to study (repeatable)");
  if (with_integrators) {
    app.add_option("--integrator,-i", integrators, "Integrator (repeatable; default: all built-in)");
  }
  app.add_option("--size", cloth_size, "Cloth grid size n (n x n particles)")->capture_default_str();
}

std::vector<Problem> Selection::load_problems(const std::vector<std::string>& defaults) const {
  std::vector<Problem> out;
  ProblemOptions options;
  options.cloth_size = cloth_size;
  std::vector<std::string> names = problems;
  if (names.empty() && scenes.empty()) {
    names = defaults;
    if (names.empty()) {
      for (const auto& e : problem_catalog()) names.emplace_back(e.name);
    }
  }
  try {
    for (const auto& n : names) out.push_back(make_problem(n, options));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--problem: ") + e.what());
  }
  for (const auto& s : scenes) out.push_back(read_scene(s));  // SceneError names the file and place
  return out;
}

std::vector<IntegratorChoice> Selection::load_integrators() const {
  if (integrators.empty()) return all_builtin_integrators();
  std::vector<IntegratorChoice> out;
  try {
    for (const auto& n : integrators) out.push_back(builtin_integrator(n));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }
  return out;
}

void Control::add_options(CLI::App& app) {
  app.add_option("--jobs,-j", jobs, "Cases run in parallel (default: all cores)");
  app.add_flag("--quiet,-q", quiet, "No progress bar");
  app.add_option("--shard", shard, "Run the deterministic slice K of N (K/N, K from 0)");
  app.add_option("--out,-o", out, "Output folder for the tables")->capture_default_str();
  app.add_option("--format", format, "Print the main table to stdout as csv, md or json")
      ->check(CLI::IsMember({"csv", "md", "json"}));
}

RunControl Control::run_control() const {
  RunControl rc;
  rc.jobs = jobs == 0 ? default_jobs() : jobs;
  rc.progress = !quiet && Progress::stderr_is_terminal();
  if (!shard.empty()) {
    unsigned k = 0, n = 0;
    char slash = 0;
    std::istringstream in(shard);
    if (!(in >> k >> slash >> n) || slash != '/' || n == 0 || k >= n || !in.eof()) {
      throw UsageError("--shard: expected K/N with 0 <= K < N, got '" + shard + "'");
    }
    rc.shard_index = k;
    rc.shard_count = n;
  }
  return rc;
}

StudyInputs load_study_inputs(const Selection& selection, const Control& control,
                              const std::vector<std::string>& default_problems) {
  return {selection.load_problems(default_problems), selection.load_integrators(), control.run_control()};
}

void publish(const Control& control, const std::vector<const Table*>& tables, const Table& shown,
             const nlohmann::json& manifest_in) {
  nlohmann::json manifest = manifest_in;
  if (!manifest.contains("wall_seconds")) {
    manifest["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - control.started).count();
  }
  for (const Table* t : tables) write_table(control.out, *t, manifest);
  if (control.format == "csv") {
    std::cout << to_csv(shown);
  } else if (control.format == "json") {
    std::cout << to_json(shown, manifest).dump(2) << "\n";
  } else {
    std::cout << to_markdown(shown) << "\n";
  }
}

void require_positive(const std::string& option, double value) {
  if (!std::isfinite(value) || value <= 0) {
    throw UsageError(option + ": expected a finite value > 0, got " + std::to_string(value));
  }
}

}  // namespace odeval::cli

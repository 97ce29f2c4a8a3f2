#include "common.hpp"

#include <odeval/execution/interrupt.hpp>
#include <odeval/execution/parallel.hpp>
#include <odeval/execution/progress.hpp>
#include <odeval/plugins/plugin_integrator.hpp>
#include <odeval/problems/scene.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace odeval::cli {

using execution::all_builtin_integrators;
using execution::builtin_integrator;
using execution::default_jobs;
using execution::IntegratorChoice;
using execution::Progress;
using execution::RunControl;
using execution::throw_if_interrupted;
using output::add_tables;
using output::Publication;
using output::run_record;
using output::Table;
using output::to_csv;
using output::to_json;
using output::to_markdown;
using plugins::load_plugin_integrator;
using plugins::PluginError;
using references::current_build_identity;
using references::default_reference_cache_dir;
using references::ReferenceCache;
using references::ReferenceSource;
using runs::available_memory_bytes;
using runs::memory_refusal;
using runs::MemoryEstimate;

void Selection::add_options(CLI::App& app, bool with_integrators) {
  app.add_option("--problem,-p", problems, "Built-in problem (repeatable); see `odeval list`");
  app.add_option("--scene", scenes, "Scene file (JSON) to study (repeatable)");
  if (with_integrators) {
    app.add_option("--integrator,-i", integrators,
                   "Integrator (repeatable; default: all built-in, or only the plugins when --plugin is given)");
    add_plugin_option(app, plugins);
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
  if (integrators.empty() && plugins.empty()) return all_builtin_integrators();
  std::vector<IntegratorChoice> out;
  try {
    for (const auto& n : integrators) out.push_back(builtin_integrator(n));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }
  for (auto& p : load_plugins(plugins)) out.push_back(std::move(p));
  return out;
}

void add_plugin_option(CLI::App& app, std::vector<std::string>& files) {
  app.add_option(
      "--plugin", files,
      "Integrator plugin: a shared library exporting odeval_plugin (studies/plugins/include/odeval/plugin.h; "
      "repeatable); it is named by the name it reports");
}

std::vector<IntegratorChoice> load_plugins(const std::vector<std::string>& files) {
  std::vector<IntegratorChoice> out;
  std::vector<std::string> loaded_from;
  for (const auto& file : files) {
    try {
      out.push_back(load_plugin_integrator(file));
    } catch (const PluginError& e) {
      throw UsageError(std::string("--plugin: ") + e.what());
    }
    for (std::size_t k = 0; k + 1 < out.size(); ++k) {
      if (out[k].name == out.back().name) {
        throw UsageError("--plugin: " + file + " and " + loaded_from[k] + " both name their integrator '" +
                         out.back().name + "'");
      }
    }
    loaded_from.push_back(file);
  }
  return out;
}

void add_precision_option(CLI::App& app, std::string& value) {
  app.add_option("--precision", value,
                 "Scalar the integrators step in: double, float (the explicit methods and xpbd; the problem rounded "
                 "to float, measured in double against the same double reference) or both, each its own case "
                 "(default: double)")
      ->check(CLI::IsMember({"double", "float", "both"}));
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
  RunControl rc{.jobs = jobs_or_all_cores(jobs), .progress = !quiet && Progress::stderr_is_terminal(), .stop = stop};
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

void CacheOptions::add_options(CLI::App& app) {
  auto* dir_option = app.add_option("--cache-dir", dir,
                                    "Reference cache folder (default: $XDG_CACHE_HOME/odeval or $HOME/.cache/odeval): "
                                    "solved references are kept there and a repeated run does no reference work");
  app.add_flag("--no-cache", off, "Neither read nor write the reference cache: solve every reference")
      ->excludes(dir_option);
  app.add_option("--cvode-vector", cvode_vector,
                 "N_Vector of the CVODE references: odeval (default: odeval's own, optimised) or sundials-serial "
                 "(SUNDIALS' serial vector); the same results bit for bit")
      ->check(CLI::IsMember({"odeval", "sundials-serial"}));
}

namespace {

// Why `dir` cannot hold the cache, or empty when it can.
std::string cache_dir_problem(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "references", ec);
  if (ec) return "cannot create it (" + ec.message() + ")";
  const std::filesystem::path probe = dir / "references" / ".odeval-write-test";
  {
    std::ofstream out(probe);
    if (!out) return "not writable";
  }
  std::filesystem::remove(probe, ec);
  return {};
}

}  // namespace

std::shared_ptr<ReferenceSource> CacheOptions::open() const {
  std::optional<ReferenceCache> cache;
  if (!off && !dir.empty()) {
    if (const std::string why = cache_dir_problem(dir); !why.empty())
      throw UsageError("--cache-dir " + dir + ": " + why);
    cache.emplace(dir);
  } else if (!off) {
    const auto fallback = default_reference_cache_dir(std::getenv("XDG_CACHE_HOME"), std::getenv("HOME"));
    const std::string why = fallback ? cache_dir_problem(*fallback) : std::string();
    if (!fallback) {
      std::cerr << "odeval: warning: no reference cache: neither XDG_CACHE_HOME nor HOME is an absolute path "
                   "(give --cache-dir DIR); every reference is solved\n";
    } else if (!why.empty()) {
      std::cerr << "odeval: warning: no reference cache: " << fallback->string() << ": " << why
                << " (give --cache-dir DIR); every reference is solved\n";
    } else {
      cache.emplace(*fallback);
    }
  }
  return std::make_shared<ReferenceSource>(std::move(cache), current_build_identity(), std::cerr, cvode_vector);
}

void report_reference_work(const std::string& command, const ReferenceSource& source, nlohmann::json* manifest) {
  std::cerr << "odeval " << command << ": references: " << source.solves() << " solved, " << source.cache_hits()
            << " from the cache (" << source.cache_description() << ")\n";
  if (manifest) {
    (*manifest)["reference_solves"] = source.solves();
    (*manifest)["reference_cache_hits"] = source.cache_hits();
    (*manifest)["reference_cache"] = source.cache_description();
  }
}

void publish(const Control& control, const std::vector<const Table*>& tables, const Table& shown,
             const nlohmann::json& manifest_in) {
  throw_if_interrupted(control.stop);
  nlohmann::json manifest = manifest_in;
  if (!manifest.contains("wall_seconds")) {
    manifest["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - control.started).count();
  }
  if (control.run) {
    std::vector<std::string> names;
    for (const Table* t : tables) names.push_back(t->name);
    manifest["run"] = run_record(*control.run, names, control.shard);
  }
  Publication publication(control.out, std::cerr);
  add_tables(publication, tables, std::vector<nlohmann::json>(tables.size(), manifest));
  publication.commit();
  if (control.format == "csv") {
    std::cout << to_csv(shown);
  } else if (control.format == "json") {
    std::cout << to_json(shown, manifest).dump(2) << "\n";
  } else {
    std::cout << to_markdown(shown) << "\n";
  }
}

void refuse_if_too_large(const std::string& command, const MemoryEstimate& estimate, const std::string& input) {
  const std::string why = memory_refusal(estimate, input, available_memory_bytes());
  if (!why.empty()) throw UsageError(command + ": " + why);
}

std::string size_inputs(const Selection& selection, const std::vector<Problem>& problems, const std::string& more) {
  std::string out;
  const auto append = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (selection.cloth_size != ProblemOptions{}.cloth_size) {
    for (const auto& p : problems) {
      if (p.name == "cloth") {
        append("--size " + std::to_string(selection.cloth_size) + " (cloth: " + std::to_string(p.system.size()) +
               " particles)");
      }
    }
  }
  if (!more.empty()) append(more);
  return out.empty() ? "the selected problems" : out;
}

unsigned jobs_or_all_cores(const std::optional<unsigned>& jobs) {
  if (jobs == 0u) throw UsageError("--jobs: expected at least 1, got 0");
  return jobs.value_or(default_jobs());
}

void require_positive(const std::string& option, double value) {
  if (!std::isfinite(value) || value <= 0) {
    throw UsageError(option + ": expected a finite value > 0, got " + std::to_string(value));
  }
}

}  // namespace odeval::cli

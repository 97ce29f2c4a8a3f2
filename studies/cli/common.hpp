#pragma once
// What the subcommands share: problem and integrator selection, run control,
// output folders and the table printed to stdout.

#include <odeval/execution/study_inputs.hpp>
#include <odeval/output/output.hpp>
#include <odeval/output/run_record.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/references/reference_source.hpp>
#include <odeval/runs/memory_estimate.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

namespace odeval::cli {

using execution::IntegratorChoice;
using execution::RunControl;
using output::RunIdentity;
using output::Table;
using references::ReferenceSource;
using runs::MemoryEstimate;

// Exit codes (docs/outputs.md): 0 success; 1 a run-time failure; 2 bad
// usage or input; 3 the study finished but is incomplete (a reference failed
// somewhere); 4 the outputs could not be written (an --out folder that cannot
// be created or written to, or a failed publication: OutputError); 128 + N
// stopped by signal N (130 SIGINT, 143 SIGTERM; main.cpp).
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitIncomplete = 3;
inline constexpr int kExitOutput = 4;

// An error in what the user asked for: reported with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Selection {
  std::vector<std::string> problems;     // --problem (empty: the command's default)
  std::vector<std::string> scenes;       // --scene
  std::vector<std::string> integrators;  // --integrator (empty: all built-in, unless plugins are given)
  std::vector<std::string> plugins;      // --plugin: shared libraries (studies/plugins/include/odeval/plugin.h)
  int cloth_size = 16;
  void add_options(CLI::App& app, bool with_integrators = true);
  // Throws UsageError with the valid names on unknown ones.
  [[nodiscard]] std::vector<Problem> load_problems(const std::vector<std::string>& defaults = {}) const;
  // The built-in integrators named, then the plugins; only the plugins when
  // no --integrator is given with them.
  [[nodiscard]] std::vector<IntegratorChoice> load_integrators() const;
};

// Adds the repeatable --plugin option to `app`, filling `files`.
void add_plugin_option(CLI::App& app, std::vector<std::string>& files);
// Loads each plugin file; throws UsageError naming the file and what is wrong
// with it (cannot be loaded, no odeval_plugin, another ABI version, a missing
// field, a name taken by a built-in or by another plugin).
[[nodiscard]] std::vector<IntegratorChoice> load_plugins(const std::vector<std::string>& files);

struct Control {
  std::optional<unsigned> jobs;  // none: all cores
  bool quiet = false;
  std::string shard;  // "K/N"
  std::string out = "results";
  std::string format;  // print one table to stdout: csv, md, json
  // When the command started (the subcommands are registered as main starts).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::stop_token stop;  // Invocation::stop, set where the subcommand is registered
  // &Invocation::run, set there too: filled in once the command line is
  // parsed, it names the run in every table's manifest.
  const RunIdentity* run = nullptr;
  void add_options(CLI::App& app);
  [[nodiscard]] RunControl run_control() const;  // throws UsageError on a bad --shard
};

// --precision double|float|both into `value` (checked by CLI11; its
// meaning: runs::parse_precisions).
void add_precision_option(CLI::App& app, std::string& value);

// The reference cache of the commands that solve references: --cache-dir,
// --no-cache; and --cvode-vector, the N_Vector their CVODE references use.
struct CacheOptions {
  std::string dir;  // empty: default_reference_cache_dir(), or no cache when there is none
  bool off = false;
  std::string cvode_vector;  // empty: the reference library's default (odeval)
  void add_options(CLI::App& app);
  // The run's reference source. Throws UsageError when an explicit
  // --cache-dir cannot be created or written; an unusable default folder
  // means no cache, with a warning on stderr.
  [[nodiscard]] std::shared_ptr<ReferenceSource> open() const;
};

// Says on stderr how many references `command` solved and how many came
// from the cache, and records both in the manifest (reference_solves,
// reference_cache_hits, reference_cache) when one is given.
void report_reference_work(const std::string& command, const ReferenceSource& source,
                           nlohmann::json* manifest = nullptr);

// What main hands every subcommand: the command line as typed (for
// manifests), and the slot where the chosen subcommand leaves its action.
struct Invocation {
  std::string command_line;
  std::function<int()> action;
  // Triggered by SIGINT or SIGTERM (signals.hpp): the action then ends with
  // odeval::Interrupted, and main says `interrupted_outcome`, what an
  // interrupted run of this command leaves behind.
  std::stop_token stop;
  std::string interrupted_outcome = "no tables written";
  // This run, for the manifests (run_record.hpp): made by main once the
  // command line is parsed.
  RunIdentity run;
};

// One registration function per subcommand (cmd_*.cpp).
void add_list(CLI::App& app, Invocation& inv);
void add_export(CLI::App& app, Invocation& inv);
void add_run(CLI::App& app, Invocation& inv);
void add_crosscheck(CLI::App& app, Invocation& inv);
void add_convergence(CLI::App& app, Invocation& inv);
void add_drift(CLI::App& app, Invocation& inv);
void add_stability(CLI::App& app, Invocation& inv);
void add_workprecision(CLI::App& app, Invocation& inv);
void add_advise(CLI::App& app, Invocation& inv);
void add_study(CLI::App& app, Invocation& inv);
void add_report(CLI::App& app, Invocation& inv);
void add_merge(CLI::App& app, Invocation& inv);
void add_gate(CLI::App& app, Invocation& inv);

// The report script refused the folder's tables (exit status 2: a corrupt
// table, or tables that are not whole runs); it said why on stderr.
struct ReportInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs the report script on a results folder; returns false (after saying
// why on stderr) when no suitable Python was found at configure time. A
// triggered `stop` ends the script (and its workers) and throws Interrupted.
// Throws ReportInputError when the script refuses the tables, and
// std::runtime_error when it fails otherwise. `progress`: the script draws
// the studies' progress line as its figures are done.
bool build_report(const std::string& dir, const std::stop_token& stop, bool progress);

// Publishes the tables to the output folder as one publication, all or none
// (publication.hpp; OutputError on failure), and prints `shown` to stdout in
// the requested format (Markdown by default). The manifest gains the wall
// time since the command started, unless it has one, and the run record
// (run_record.hpp) naming every table of the publication. Throws
// Interrupted, writing nothing, when a stop was requested: an interrupted
// run publishes no table (a stop requested while the tables are written
// lets them all be written).
void publish(const Control& control, const std::vector<const Table*>& tables, const Table& shown,
             const nlohmann::json& manifest);

// Throws UsageError (exit status 2, nothing written yet) when `estimate`
// needs more memory than the machine has: "COMMAND: INPUT needs about ...".
void refuse_if_too_large(const std::string& command, const MemoryEstimate& estimate, const std::string& input);

// What sets a study's size, to name in a refusal: "--size 1000 (cloth:
// 1000000 particles)", "--t-end 1e+09", or "the selected problems".
[[nodiscard]] std::string size_inputs(const Selection& selection, const std::vector<Problem>& problems,
                                      const std::string& more = {});

// --jobs: the number given, or all cores when none is. Throws UsageError on 0.
[[nodiscard]] unsigned jobs_or_all_cores(const std::optional<unsigned>& jobs);

// Throws UsageError naming the option when a value is not finite and > 0.
void require_positive(const std::string& option, double value);

}  // namespace odeval::cli

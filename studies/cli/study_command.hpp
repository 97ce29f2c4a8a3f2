#pragma once
// What every study command does around its study: the problem, integrator,
// run and cache options; then its own options read into its settings, the
// problems and integrators loaded, a run too large for the machine refused,
// the references opened, the output folder prepared, the study run and its
// tables published. A cmd_*.cpp file gives its own options and its run.

#include "common.hpp"

#include <odeval/references/problem_reference.hpp>
#include <odeval/runs/manifest.hpp>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace odeval::cli {

// What a study command is, apart from its own options.
// (Every member has an initializer: a designated initializer may leave any out.)
struct StudyDescription {
  std::string name{};
  std::string description{};
  std::vector<std::string> default_problems{};  // when neither --problem nor --scene is given; empty: the catalog
  bool integrators = true;                      // --integrator and --plugin
  bool references = true;                       // it solves references: --cache-dir, --no-cache, --cvode-vector
};

// What a study command runs on, loaded and validated from its options.
struct StudyInputs {
  std::vector<Problem> problems;
  std::vector<IntegratorChoice> integrators;
  RunControl control;
};

// The options every study command has.
struct StudyOptions {
  Selection selection;
  Control control;
  CacheOptions cache;  // only on the commands that solve references
};

// What a study command's run is given: its problems and integrators loaded,
// the run control with the references opened (on a command that solves
// them), the output folder prepared.
class StudyRun {
 public:
  StudyRun(const StudyDescription& about, const StudyOptions& options, StudyInputs inputs,
           const std::string& command_line);

  [[nodiscard]] const std::vector<Problem>& problems() const { return inputs_.problems; }
  [[nodiscard]] const std::vector<IntegratorChoice>& integrators() const { return inputs_.integrators; }
  [[nodiscard]] const RunControl& control() const { return inputs_.control; }
  [[nodiscard]] const Control& options() const { return options_.control; }

  // Publishes the tables (publish() in common.hpp). Their manifest is
  // make_manifest's (the problems, the integrators on a command that takes
  // them, the command line) with `manifest` added; on a command that solves
  // references, says first how many it solved and records that in it.
  void publish(const std::vector<const Table*>& tables, const Table& shown) const;
  // The same, the manifest naming the references the tables were measured
  // against (references_used): ProblemReferences, or shared pointers to them.
  template <class References>
  void publish(const std::vector<const Table*>& tables, const Table& shown, const References& references_used) {
    manifest["references_used"] = runs::describe_references(references_used);
    publish(tables, shown);
  }

  // What the run adds to its tables' manifest.
  nlohmann::json manifest = nlohmann::json::object();

 private:
  const StudyDescription& about_;
  const StudyOptions& options_;
  StudyInputs inputs_;
  std::string command_line_;
};

// Adds the subcommand `about.name` with the options every study command has.
CLI::App* add_study_subcommand(CLI::App& app, Invocation& inv, const StudyDescription& about, StudyOptions& options);

// What sets a study's size: its memory estimate, and what of its own options
// to name in a refusal besides the selection ("--t-end 1e+09"; empty: none).
struct StudySize {
  MemoryEstimate estimate{};
  std::string inputs{};
};

// Loads the inputs, refuses a run whose `size` (when given) is more than the
// machine's memory, opens the references, prepares the output folder and
// runs `run`; returns its exit status.
int run_study(const StudyDescription& about, const StudyOptions& options, const std::string& command_line,
              const std::function<StudySize(const StudyInputs&)>& size, const std::function<int(StudyRun&)>& run);

// A study command: what it is, its own options (`Options`, filled from the
// command line) and the settings of its study read from them.
template <class Options, class Settings = Options>
struct StudyCommand {
  StudyDescription about{};
  void (*add_options)(CLI::App&, Options&) = nullptr;  // nullptr: no options of its own
  // Throws UsageError on a bad value, before anything is loaded. nullptr
  // (only where Settings is Options): the options are the settings.
  Settings (*settings)(const Options&) = nullptr;
  StudySize (*size)(const Settings&, const StudyInputs&) = nullptr;  // nullptr: not estimated
  int (*run)(const Settings&, StudyRun&) = nullptr;                  // required; its exit status
};

template <class Options, class Settings>
void add_study_command(CLI::App& app, Invocation& inv, const StudyCommand<Options, Settings>& command) {
  struct Args {
    StudyOptions study;
    Options own;
  };
  if (!command.run || (!std::is_same_v<Options, Settings> && !command.settings)) {
    throw std::logic_error("study command " + command.about.name + ": no run, or no settings from its options");
  }
  auto args = std::make_shared<Args>();
  auto about = std::make_shared<const StudyDescription>(command.about);
  CLI::App* cmd = add_study_subcommand(app, inv, *about, args->study);
  if (command.add_options) command.add_options(*cmd, args->own);
  const auto settings_of = command.settings;
  const auto size = command.size;
  const auto run = command.run;
  cmd->callback([&inv, args, about, settings_of, size, run] {
    inv.action = [&inv, args, about, settings_of, size, run] {
      const Settings settings = [&]() -> Settings {
        if constexpr (std::is_same_v<Options, Settings>) {
          if (!settings_of) return args->own;
        }
        return settings_of(args->own);
      }();
      std::function<StudySize(const StudyInputs&)> sized;
      if (size) sized = [&](const StudyInputs& in) { return size(settings, in); };
      return run_study(*about, args->study, inv.command_line, sized,
                       [&](StudyRun& study) { return run(settings, study); });
    };
  });
}

}  // namespace odeval::cli

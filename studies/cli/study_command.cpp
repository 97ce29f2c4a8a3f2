#include "study_command.hpp"

#include <odeval/runs/manifest.hpp>

#include <utility>

namespace odeval::cli {

using output::prepare_output_dir;
using runs::describe_references;
using runs::make_manifest;

StudyRun::StudyRun(const StudyDescription& about, const StudyOptions& options, StudyInputs inputs,
                   const std::string& command_line)
    : about_(about), options_(options), inputs_(std::move(inputs)), command_line_(command_line) {}

void StudyRun::publish(const std::vector<const Table*>& tables, const Table& shown) const {
  nlohmann::json full = make_manifest(
      inputs_.problems, about_.integrators ? inputs_.integrators : std::vector<IntegratorChoice>{}, command_line_);
  full.update(manifest);
  if (about_.references) report_reference_work(about_.name, *inputs_.control.references, &full);
  cli::publish(options_.control, tables, shown, full);
}

CLI::App* add_study_subcommand(CLI::App& app, Invocation& inv, const StudyDescription& about, StudyOptions& options) {
  CLI::App* cmd = app.add_subcommand(about.name, about.description);
  options.selection.add_options(*cmd, about.integrators);
  options.control.add_options(*cmd);
  options.control.stop = inv.stop;
  options.control.run = &inv.run;
  if (about.references) options.cache.add_options(*cmd);
  return cmd;
}

int run_study(const StudyDescription& about, const StudyOptions& options, const std::string& command_line,
              const std::function<StudySize(const StudyInputs&)>& size, const std::function<int(StudyRun&)>& run) {
  StudyInputs in{.problems = options.selection.load_problems(about.default_problems),
                 .integrators = options.selection.load_integrators(),
                 .control = options.control.run_control()};
  if (size) {
    const StudySize s = size(in);
    refuse_if_too_large(about.name, s.estimate, size_inputs(options.selection, in.problems, s.inputs));
  }
  if (about.references) in.control.references = options.cache.open();
  prepare_output_dir(options.control.out);
  StudyRun study(about, options, std::move(in), command_line);
  return run(study);
}

}  // namespace odeval::cli

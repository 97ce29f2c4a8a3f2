// odeval export PROBLEM: a built-in problem as a scene file on stdout.
#include "common.hpp"

#include <odeval/problems/scene.hpp>

#include <iostream>

namespace odeval::cli {

void add_export(CLI::App& app, Invocation& inv) {
  auto* cmd = app.add_subcommand("export", "Write a built-in problem as a scene file (JSON) to stdout");
  auto name = std::make_shared<std::string>();
  auto size = std::make_shared<int>(16);
  cmd->add_option("problem", *name, "Built-in problem; see `odeval list problems`")->required();
  cmd->add_option("--size", *size, "Cloth grid size n")->capture_default_str();
  cmd->callback([&inv, name, size] {
    inv.action = [name, size] {
      ProblemOptions options;
      options.cloth_size = *size;
      std::cout << write_scene(make_problem(*name, options));
      return 0;
    };
  });
}

}  // namespace odeval::cli

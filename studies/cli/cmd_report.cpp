// odeval report DIR: plots and the HTML report from existing study outputs.
#include "common.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace odeval::cli {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

bool build_report(const std::string& dir) {
  const std::string python = ODEVAL_PYTHON;
  if (python.empty()) {
    std::cerr << "odeval: report skipped: " << ODEVAL_PYTHON_STATUS << "\n";
    return false;
  }
  // The script is found beside the sources at build time; ODEVAL_REPORT_SCRIPT
  // in the environment overrides it (e.g. for an installed tree).
  const char* override_script = std::getenv("ODEVAL_REPORT_SCRIPT");
  const std::string script = override_script ? override_script : ODEVAL_REPORT_SCRIPT;
  const std::string command = quoted(python) + " " + quoted(script) + " " + quoted(dir);
  const int status = std::system(command.c_str());
  if (status != 0) throw std::runtime_error("report: " + command + " failed (status " + std::to_string(status) + ")");
  return true;
}

void add_report(CLI::App& app, Invocation& inv) {
  auto dir = std::make_shared<std::string>("results");
  auto* cmd = app.add_subcommand("report", "Build the plots and DIR/report/index.html from a results folder");
  cmd->add_option("dir", *dir, "Results folder written by a study")->capture_default_str();
  cmd->callback([&inv, dir] {
    inv.action = [dir] {
      if (!std::filesystem::is_directory(*dir)) throw UsageError("report: no results folder " + *dir);
      return build_report(*dir) ? 0 : kExitFailure;
    };
  });
}

}  // namespace odeval::cli

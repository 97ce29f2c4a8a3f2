// odeval report DIR: plots and the HTML report from existing study outputs,
// drawn by the Python package odeval_report (reports/odeval_report).
#include "common.hpp"

#include <odeval/execution/progress.hpp>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

namespace odeval::cli {

namespace {

namespace fs = std::filesystem;

// Where the report package is looked for: installed, beside the executable
// (ODEVAL_REPORT_INSTALL_DIR is relative to the bin directory, so a moved
// prefix still works), then in the source tree the executable was built from.
// An installed odeval takes its own copy even when that tree still exists.
std::vector<fs::path> report_package_candidates() {
  std::vector<fs::path> candidates;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back((executable.parent_path() / ODEVAL_REPORT_INSTALL_DIR).lexically_normal());
  candidates.emplace_back(ODEVAL_REPORT_SOURCE_DIR);
  return candidates;
}

// The folder holding odeval_report/ (what goes on PYTHONPATH), or nullopt.
std::optional<fs::path> find_report_package() {
  for (const auto& dir : report_package_candidates()) {
    std::error_code error;
    if (fs::is_regular_file(dir / "odeval_report" / "__main__.py", error)) return dir;
  }
  return std::nullopt;
}

std::string report_script_override() {
  const char* script = std::getenv("ODEVAL_REPORT_SCRIPT");
  return script ? script : "";
}

// This process's environment with PYTHONPATH led by `package_dir` and no
// bytecode written (the package may sit in a source tree or a read-only prefix).
std::vector<std::string> report_environment(const fs::path& package_dir) {
  std::vector<std::string> env;
  std::string python_path = package_dir.string();
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    if (entry.starts_with("PYTHONPATH=")) {
      if (entry.size() > 11) python_path += ":" + std::string(entry.substr(11));
    } else if (!entry.starts_with("PYTHONDONTWRITEBYTECODE=")) {
      env.emplace_back(entry);
    }
  }
  env.push_back("PYTHONPATH=" + python_path);
  env.push_back("PYTHONDONTWRITEBYTECODE=1");
  return env;
}

std::vector<char*> c_strings(const std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (const auto& s : strings) pointers.push_back(const_cast<char*>(s.c_str()));
  pointers.push_back(nullptr);
  return pointers;
}

// Runs `argv` with the environment `env` as a child and returns its exit
// status (128 + N when killed by signal N). The child gets the default signal
// mask and dispositions (this process blocks SIGINT and SIGTERM: see
// signals.hpp) and a process group of its own, so that a stop can end it with
// its worker processes: on a stop request it is sent SIGTERM, then SIGKILL
// after half a second, is reaped, and Interrupted is thrown.
int run_child(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::stop_token& stop) {
  std::vector<char*> args = c_strings(argv);
  std::vector<char*> envp = c_strings(env);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], nullptr, &attr, args.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  if (spawned != 0) throw std::runtime_error("report: cannot run " + argv[0] + ": " + std::strerror(spawned));
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> terminated;  // when SIGTERM was sent
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      if (terminated) throw Interrupted();
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (done < 0 && errno != EINTR)
      throw std::runtime_error("report: waitpid failed: " + std::string(std::strerror(errno)));
    if (stop.stop_requested() && !terminated) {
      kill(-pid, SIGTERM);
      terminated = Clock::now();
    } else if (terminated && Clock::now() - *terminated > std::chrono::milliseconds(500)) {
      kill(-pid, SIGKILL);
    }
    // Polled: a stop request must be seen within a second, and the report
    // runs for tens of seconds, so 20 ms costs nothing.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The report command's --help footer: what runs, from where, and the override.
std::string report_help() {
  const auto package_dir = find_report_package();
  const std::string python = ODEVAL_PYTHON;
  return "The report is the Python package odeval_report, run as `PYTHON -m odeval_report DIR` with " +
         (python.empty() ? std::string("no Python (") + ODEVAL_PYTHON_STATUS + ")" : "PYTHON " + python) +
         " and the package from " +
         (package_dir ? package_dir->string() : std::string("nowhere (missing: reinstall odeval)")) +
         ".\nODEVAL_REPORT_SCRIPT=FILE in the environment runs `PYTHON FILE DIR` instead (a report script of "
         "one's own, given the results folder as its one argument), with the environment unchanged.\n"
         "Exit status 2 when the report refuses the folder's tables (corrupt, or not whole runs).";
}

}  // namespace

bool build_report(const std::string& dir, const std::stop_token& stop, bool progress) {
  const std::string python = ODEVAL_PYTHON;
  if (python.empty()) {
    std::cerr << "odeval: report skipped: " << ODEVAL_PYTHON_STATUS << "\n";
    return false;
  }
  std::vector<std::string> argv;
  std::vector<std::string> env;
  if (const std::string script = report_script_override(); !script.empty()) {
    argv = {python, script, dir};
    for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
  } else if (const auto package_dir = find_report_package()) {
    argv = {python, "-m", "odeval_report", dir};
    if (progress) argv.emplace_back("--progress");
    env = report_environment(*package_dir);
  } else {
    std::string looked;
    for (const auto& candidate : report_package_candidates())
      looked += (looked.empty() ? "" : ", ") + (candidate / "odeval_report").string();
    throw std::runtime_error("report: the report package is missing (looked for " + looked +
                             "); reinstall odeval, or set ODEVAL_REPORT_SCRIPT to a report script");
  }
  const int status = run_child(argv, env, stop);
  if (status == 2) throw ReportInputError("report: the tables in " + dir + " were refused (the reason is above)");
  if (status != 0) {
    std::string command;
    for (const auto& a : argv) command += (command.empty() ? "" : " ") + a;
    throw std::runtime_error("report: " + command + " failed (status " + std::to_string(status) + ")");
  }
  return true;
}

void add_report(CLI::App& app, Invocation& inv) {
  auto dir = std::make_shared<std::string>("results");
  auto* cmd = app.add_subcommand("report", "Build the plots and DIR/report/index.html from a results folder");
  cmd->add_option("dir", *dir, "Results folder written by a study")->capture_default_str();
  cmd->footer([] { return report_help(); });  // looked up only when --help is asked for
  cmd->callback([&inv, dir] {
    inv.interrupted_outcome = "the report was not finished";
    inv.action = [&inv, dir] {
      if (!std::filesystem::is_directory(*dir)) throw UsageError("report: no results folder " + *dir);
      try {
        return build_report(*dir, inv.stop, execution::Progress::stderr_is_terminal()) ? 0 : kExitFailure;
      } catch (const ReportInputError& e) {
        throw UsageError(e.what());
      }
    };
  });
}

}  // namespace odeval::cli

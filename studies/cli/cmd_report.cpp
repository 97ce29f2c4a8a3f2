// odeval report DIR: plots and the HTML report from existing study outputs.
#include "common.hpp"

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
#include <thread>
#include <vector>

namespace odeval::cli {

namespace {

// Runs `argv` as a child and returns its exit status (128 + N when killed by
// signal N). The child gets the default signal mask and dispositions (this
// process blocks SIGINT and SIGTERM: see signals.hpp) and a process group of
// its own, so that a stop can end it with its worker processes: on a stop
// request it is sent SIGTERM, then SIGKILL after half a second, is reaped,
// and Interrupted is thrown.
int run_child(const std::vector<std::string>& argv, const std::stop_token& stop) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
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
  const int spawned = posix_spawnp(&pid, args[0], nullptr, &attr, args.data(), environ);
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

}  // namespace

bool build_report(const std::string& dir, const std::stop_token& stop) {
  const std::string python = ODEVAL_PYTHON;
  if (python.empty()) {
    std::cerr << "odeval: report skipped: " << ODEVAL_PYTHON_STATUS << "\n";
    return false;
  }
  // The script is found beside the sources at build time; ODEVAL_REPORT_SCRIPT
  // in the environment overrides it (e.g. for an installed tree).
  const char* override_script = std::getenv("ODEVAL_REPORT_SCRIPT");
  const std::string script = override_script ? override_script : ODEVAL_REPORT_SCRIPT;
  const int status = run_child({python, script, dir}, stop);
  if (status == 2) throw ReportInputError("report: the tables in " + dir + " were refused (the reason is above)");
  if (status != 0) {
    throw std::runtime_error("report: " + python + " " + script + " " + dir + " failed (status " +
                             std::to_string(status) + ")");
  }
  return true;
}

void add_report(CLI::App& app, Invocation& inv) {
  auto dir = std::make_shared<std::string>("results");
  auto* cmd = app.add_subcommand("report", "Build the plots and DIR/report/index.html from a results folder");
  cmd->add_option("dir", *dir, "Results folder written by a study")->capture_default_str();
  cmd->callback([&inv, dir] {
    inv.interrupted_outcome = "the report was not finished";
    inv.action = [&inv, dir] {
      if (!std::filesystem::is_directory(*dir)) throw UsageError("report: no results folder " + *dir);
      try {
        return build_report(*dir, inv.stop) ? 0 : kExitFailure;
      } catch (const ReportInputError& e) {
        throw UsageError(e.what());
      }
    };
  });
}

}  // namespace odeval::cli

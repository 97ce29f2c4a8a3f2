#include <odeval/execution/progress.hpp>

#include <unistd.h>
#include <cstdio>

namespace odeval::execution {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {
  if (enabled_) draw();
}

Progress::~Progress() {
  if (enabled_) std::fputs("\n", stderr);
}

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) != 0; }

void Progress::advance() {
  std::lock_guard lock(mutex_);
  ++done_;
  if (enabled_) draw();
}

void Progress::draw() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ ? elapsed * static_cast<double>(total_ - done_) / static_cast<double>(done_) : 0.0;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%-14s [%s] %zu/%zu  %.1fs elapsed, ETA %.1fs ", label_.c_str(), bar.c_str(), done_, total_,
               elapsed, eta);
  std::fflush(stderr);
}

}  // namespace odeval::execution

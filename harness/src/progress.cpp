#include "urabench/harness/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace urabench::harness {

Progress::Progress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled && total > 0), tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() { finish(); }

void Progress::finish() {
  {
    std::lock_guard lock(mutex_);
    if (stop_) return;
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (enabled_) print(true);
}

void Progress::loop() {
  const auto period = tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000);
  std::unique_lock lock(mutex_);
  while (!cv_.wait_for(lock, period, [this] { return stop_; })) print(false);
}

void Progress::print(bool final_line) {
  const std::size_t done = done_.load(std::memory_order_relaxed);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - std::min(done, total_)) / rate : 0.0;
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    fmt::print(stderr, "\r[{:=<{}}{: <{}}] {}/{} cases  {:.1f}/s  ETA {:.0f}s   ", "", filled, "", width - filled, done,
               total_, rate, eta);
    if (final_line) fmt::print(stderr, "\n");
  } else {
    fmt::print(stderr, "progress: {}/{} cases ({:.0f}%), {:.1f} cases/s, ETA {:.0f}s\n", done, total_, 100 * frac, rate, eta);
  }
  std::fflush(stderr);
}

}  // namespace urabench::harness

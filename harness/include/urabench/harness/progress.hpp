#pragma once
// Progress of a long run on stderr: a redrawn bar on a terminal, plain lines every few seconds
// otherwise (logs, CI). Safe to tick from many threads.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>

namespace urabench::harness {

class Progress {
 public:
  Progress(std::size_t total, bool enabled);
  ~Progress();
  void tick(std::size_t n = 1) { done_.fetch_add(n, std::memory_order_relaxed); }
  void finish();

 private:
  void loop();
  void print(bool final_line);

  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace urabench::harness

#pragma once
// Progress of long work on the terminal: a live bar on a terminal, a line every few seconds
// in a log. Thread-safe; silent when disabled.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace footlab::support {

class Progress {
 public:
  // `total` units of work; `enabled` false makes every call a no-op.
  Progress(std::string label, std::uint64_t total, bool enabled = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::uint64_t units = 1);
  void finish();  // prints the final state and a newline (once)

 private:
  void draw(bool final);
  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  bool tty_;
  std::atomic<std::uint64_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace footlab::support

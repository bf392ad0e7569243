#pragma once
// Study progress on stderr: a bar redrawn in place on a terminal, one plain line per point
// otherwise (logs, CI). Thread-safe.
#include <chrono>
#include <mutex>
#include <string>

namespace granudamp {

class Progress {
 public:
  // total: points expected (peak searches may take a few more or fewer).
  Progress(int total, bool terminal);
  void pointDone(const std::string& description, bool reused);
  void finish();

 private:
  void drawBar();

  std::mutex mutex_;
  int total_, done_ = 0, reused_ = 0;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

std::string formatDuration(double seconds);  // 75 -> "1m15s"

}  // namespace granudamp

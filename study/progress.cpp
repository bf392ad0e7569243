#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace granudamp {

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

Progress::Progress(int total, bool terminal)
    : total_(std::max(total, 1)), terminal_(terminal), start_(std::chrono::steady_clock::now()) {
  if (terminal_) drawBar();
}

void Progress::pointDone(const std::string& description, bool reused) {
  const std::lock_guard lock(mutex_);
  ++done_;
  if (reused) ++reused_;
  total_ = std::max(total_, done_);
  if (terminal_) {
    drawBar();
    return;
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "[%d/%d %s] %s%s\n", done_, total_, formatDuration(elapsed).c_str(),
               description.c_str(), reused ? " (cached)" : "");
}

void Progress::drawBar() {
  constexpr int kWidth = 30;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int filled = kWidth * done_ / total_;
  // Cached points cost nothing: estimate the rest from the points that ran.
  const int ran = done_ - reused_;
  std::string left;
  if (ran > 0) left = ", about " + formatDuration(elapsed / ran * (total_ - done_)) + " left";
  std::fprintf(stderr, "\r[%s%s] %d/%d points, %s elapsed%s\033[K",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done_, total_,
               formatDuration(elapsed).c_str(), left.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace granudamp

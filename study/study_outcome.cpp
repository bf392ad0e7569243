#include "study_outcome.hpp"

#include <algorithm>
#include <unistd.h>

namespace granudamp {

std::string hostName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

std::vector<const StudyPointRecord*> sortedPoints(const StudyOutcome& outcome, int curve,
                                                  SweepDirection direction) {
  std::vector<const StudyPointRecord*> points;
  for (const StudyPointRecord& r : outcome.points) {
    if (r.curve == curve && r.direction == direction && r.role != "refine") points.push_back(&r);
  }
  std::sort(points.begin(), points.end(),
            [](const auto* a, const auto* b) { return a->x < b->x; });
  return points;
}

int widenedPeaks(const StudyOutcome& outcome) {
  return static_cast<int>(std::count_if(outcome.peaks.begin(), outcome.peaks.end(),
                                        [](const StudyPeak& p) { return p.widened; }));
}

std::vector<StudyPeak> sortedPeaks(const StudyOutcome& outcome, int curve,
                                   SweepDirection direction) {
  std::vector<StudyPeak> peaks;
  for (const StudyPeak& p : outcome.peaks) {
    if (p.curve == curve && p.direction == direction) peaks.push_back(p);
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const StudyPeak& a, const StudyPeak& b) { return a.x < b.x; });
  return peaks;
}

}  // namespace granudamp

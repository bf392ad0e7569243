#include "claims.hpp"

#include <cmath>

#include "findings/findings.hpp"
#include "output_analysis.hpp"

namespace granudamp {

FloorCount floorCount(std::span<const TrajectoryFrame> frames, double frequency, double length) {
  FloorCount f;
  f.length = length;
  if (frames.size() < 2 || !(frequency > 0.0)) return f;
  // Frames grouped by whole periods from the first (the frames are evenly spaced, each at a
  // step boundary, so the frames per period come from the spacing, not from each time).
  const double perPeriodExact = 1.0 / (frequency * (frames[1].time - frames[0].time));
  if (!std::isfinite(perPeriodExact) || perPeriodExact < 1.0) return f;
  std::vector<double> counts;
  for (const TrajectoryFrame& frame : frames) counts.push_back(frame.floorContacts);
  const MeanInterval m = wholePeriodMean(
      counts, static_cast<std::size_t>(std::round(perPeriodExact)), kConfidence);
  f.count = m.mean;
  f.periods = m.used;
  return f;
}

const char* verdictName(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Pass: return "PASS";
    case ClaimVerdict::Fail: return "FAIL";
    case ClaimVerdict::Undecided: return "UNDECIDED";
    case ClaimVerdict::NotRun: return "not run";
  }
  return "";
}

std::vector<ClaimCheck> checkClaims(const ReproductionData& data) {
  return {dampingLowersPeak(data),          responseFallsWithMassRatio(data),
          optimumRisesWithMassRatio(data),  radiusMovesOptimumAndMattersWhenShort(data),
          heightAndWidthMatterLittle(data), acrylicPeaksLowest(data),
          floorContactsGrowWithLength(data)};
}

}  // namespace granudamp

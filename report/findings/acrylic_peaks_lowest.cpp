#include "claim_judging.hpp"
#include "findings.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// A material curve by its setting, not by its label.
bool isAcrylic(const CurveSeries& c) { return c.settings.value("particles.material", "") == "acrylic"; }

std::string peakFrequencyText(const CurveSeries& k, const Location& peak) {
  return k.label + " " + formatFixed(peak.x.value, 2) + " Hz" +
         (peak.x.low == peak.x.high
              ? ""
              : " (" + formatFixed(peak.x.low, 2) + "-" + formatFixed(peak.x.high, 2) + ")");
}

}  // namespace

ClaimCheck acrylicPeaksLowest(const ReproductionData& data) {
  ClaimCheck c = claim(6, "3",
                       "acrylic particles give the peak at the lowest frequency of the four materials");
  judgeEach(c, data, {"fig3a", "fig3b"},
            [](const std::vector<CurveSeries>& curves) -> std::optional<FigureVerdict> {
              std::optional<Location> acrylic;
              std::vector<Location> others;
              std::string evidence;
              for (const CurveSeries& k : curves) {
                if (k.bare) continue;
                const Location peak = peakLocation(k);
                evidence += (evidence.empty() ? "" : ", ") + peakFrequencyText(k, peak);
                if (isAcrylic(k)) {
                  acrylic = peak;
                } else {
                  others.push_back(peak);
                }
              }
              if (!acrylic || others.empty()) return std::nullopt;
              // Below every other material: one it is surely not below is enough to fail.
              FigureVerdict v{{}, evidence};
              for (const Location& other : others) {
                v.tally.add(below(acrylic->x, other.x), std::min(acrylic->runnerUp, other.runnerUp));
              }
              return v;
            },
            "frequency of the largest r.m.s. (refined around the grid's maximum where the "
            "study refined it; where the intervals allow it): ",
            "needs fig3a or fig3b");
  return c;
}

}  // namespace granudamp

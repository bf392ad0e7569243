#include "claim_judging.hpp"
#include "findings.hpp"
#include "number_format.hpp"

namespace granudamp {

ClaimCheck dampingLowersPeak(const ReproductionData& data) {
  ClaimCheck c = claim(1, "3, 5", "granular damping lowers the peak response compared with no damper");
  judgeEach(c, data, {"fig3a", "fig3b", "fig5a", "fig5b"},
            [](const std::vector<CurveSeries>& curves) -> std::optional<FigureVerdict> {
              const auto bare = std::find_if(curves.begin(), curves.end(),
                                             [](const CurveSeries& k) { return k.bare; });
              if (bare == curves.end()) return std::nullopt;
              const Interval reference = peakOf(*bare);
              FigureVerdict v{{}, "no damper " + mm(reference.value)};
              for (const CurveSeries& k : curves) {
                if (k.bare) continue;
                const Interval peak = peakOf(k);
                v.tally.add(below(peak, reference),
                            separatingPrecision(peak.value, reference.value));
                v.evidence += ", " + k.label + " " + mmWithInterval(peak) + " (" +
                              formatFixed(100.0 * (peak.value / reference.value - 1.0), 0) +
                              "%)";
              }
              return v;
            },
            "peak r.m.s. over f [{confidence} interval]: ", "needs fig3a, fig3b, fig5a or fig5b");
  return c;
}

}  // namespace granudamp

#include "claim_judging.hpp"
#include "findings.hpp"
#include "number_format.hpp"

namespace granudamp {

ClaimCheck radiusMovesOptimumAndMattersWhenShort(const ReproductionData& data) {
  ClaimCheck c = claim(4, "8",
                       "a larger particle radius moves the optimum cavity length up, and matters "
                       "most at small cavity lengths");
  judgeEach(c, data, {"fig8"},
            [](const std::vector<CurveSeries>& all) -> std::optional<FigureVerdict> {
              const std::vector<CurveSeries> curves = sortedBy(all, "particles.radius");
              std::vector<std::string> parts;
              FigureVerdict v{optimumRises(optima(curves, parts)), ""};
              const std::vector<Interval> spread = spreads(curves);
              const Interval& shortest = spread.front();
              const Interval& longest = spread.back();
              v.tally.add(below(longest, shortest),
                          separatingPrecision(longest.value, shortest.value));
              v.evidence = "optimum " + list(parts) + "; spread across radii " +
                           spreadText(shortest) + " at L = " +
                           formatFixed(1e3 * curves.front().points.front().x, 0) + " mm against " +
                           spreadText(longest) + " at L = " +
                           formatFixed(1e3 * curves.front().points.back().x, 0) + " mm";
              return v;
            },
            "", "needs fig8");
  return c;
}

}  // namespace granudamp

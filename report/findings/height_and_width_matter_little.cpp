#include "claim_judging.hpp"
#include "findings.hpp"

#include <cmath>

namespace granudamp {

ClaimCheck heightAndWidthMatterLittle(const ReproductionData& data) {
  ClaimCheck c = claim(5, "9", "cavity height and width have little influence");
  judgeEach(c, data, {"fig9a", "fig9b"},
            [](const std::vector<CurveSeries>& curves) -> std::optional<FigureVerdict> {
              const std::vector<Interval> spread = spreads(curves);
              Interval typical{0.0, 0.0, 0.0, spread.front().confidence, INFINITY};
              bool withinIntervals = true;  // at every length the curves' intervals overlap
              for (const Interval& e : spread) {
                typical.value += e.value / static_cast<double>(spread.size());
                typical.low += e.low / static_cast<double>(spread.size());
                typical.high += e.high / static_cast<double>(spread.size());
                withinIntervals = withinIntervals && e.low == 0.0;
              }
              // Little: the spread is within the intervals, or surely at most 10%.
              FigureVerdict v;
              const Tri little = withinIntervals || typical.high <= kLittleInfluence ? Tri::Yes
                                 : typical.low > kLittleInfluence                  ? Tri::No
                                                                                   : Tri::Undecided;
              v.tally.add(little, std::abs(typical.value - kLittleInfluence) / 2.0);
              v.evidence = spreadText(typical) +
                           (withinIntervals ? ", within the points' intervals at every length" : "");
              return v;
            },
            "spread across the curves, mean over the lengths [interval] (little: at most " +
                percent(kLittleInfluence) + " or within the intervals): ",
            "needs fig9a or fig9b");
  return c;
}

}  // namespace granudamp

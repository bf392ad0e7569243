#include "claim_judging.hpp"
#include "findings.hpp"

namespace granudamp {

ClaimCheck optimumRisesWithMassRatio(const ReproductionData& data) {
  ClaimCheck c = claim(3, "7", "a higher mass ratio moves the optimum cavity length up");
  judgeEach(c, data, {"fig7"},
            [](const std::vector<CurveSeries>& curves) -> std::optional<FigureVerdict> {
              std::vector<std::string> parts;
              const std::vector<Location> best =
                  optima(sortedBy(curves, "particles.mass_ratio"), parts);
              return FigureVerdict{optimumRises(best), list(parts)};
            },
            "optimum (smallest peak r.m.s.): ", "needs fig7");
  return c;
}

}  // namespace granudamp

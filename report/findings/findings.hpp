#pragma once
// The paper's seven findings, a unit each (docs/reproduce.md lists them with their reasons).
#include "claims.hpp"

namespace granudamp {

ClaimCheck dampingLowersPeak(const ReproductionData& data);                      // 1, Figs. 3, 5
ClaimCheck responseFallsWithMassRatio(const ReproductionData& data);             // 2, Fig. 7
ClaimCheck optimumRisesWithMassRatio(const ReproductionData& data);              // 3, Fig. 7
ClaimCheck radiusMovesOptimumAndMattersWhenShort(const ReproductionData& data);  // 4, Fig. 8
ClaimCheck heightAndWidthMatterLittle(const ReproductionData& data);             // 5, Fig. 9
ClaimCheck acrylicPeaksLowest(const ReproductionData& data);                     // 6, Fig. 3
ClaimCheck floorContactsGrowWithLength(const ReproductionData& data);            // 7, Fig. 6

}  // namespace granudamp

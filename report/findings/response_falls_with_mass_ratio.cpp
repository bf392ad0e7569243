#include "claim_judging.hpp"
#include "findings.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// At most lengths (kMostLengths) each heavier bed's peak is surely below the lighter's:
// PASS once enough hold, FAIL once too many fail for that.
FigureVerdict fallsAtMostLengths(const std::vector<CurveSeries>& curves) {
  std::vector<std::string> holds, fails, open;
  double needed = 1.0;
  const std::size_t lengths = curves.front().points.size();
  for (std::size_t i = 0; i < lengths; ++i) {
    Tally here;
    for (std::size_t k = 1; k < curves.size(); ++k) {
      const Interval& heavier = curves[k].points[i].rms;
      const Interval& lighter = curves[k - 1].points[i].rms;
      here.add(below(heavier, lighter), separatingPrecision(heavier.value, lighter.value));
    }
    const std::string length = formatFixed(1e3 * curves.front().points[i].x, 0);
    switch (here.verdict()) {
      case Tri::Yes: holds.push_back(length); break;
      case Tri::No: fails.push_back(length); break;
      case Tri::Undecided:
        open.push_back(length);
        needed = std::min(needed, here.needed);
        break;
    }
  }
  const double n = static_cast<double>(lengths);
  const Tri verdict = static_cast<double>(holds.size()) >= kMostLengths * n         ? Tri::Yes
                      : static_cast<double>(fails.size()) > (1.0 - kMostLengths) * n ? Tri::No
                                                                                      : Tri::Undecided;
  FigureVerdict v;
  v.tally.add(verdict, needed);
  v.evidence = "peak r.m.s. surely falls with lambda at " + std::to_string(holds.size()) + " of " +
               std::to_string(lengths) + " cavity lengths (needed " + percent(kMostLengths) + ")" +
               (fails.empty() ? "" : "; surely not at L = " + list(fails, ", ") + " mm") +
               (open.empty() ? "" : "; undecided at L = " + list(open, ", ") + " mm");
  return v;
}

}  // namespace

ClaimCheck responseFallsWithMassRatio(const ReproductionData& data) {
  ClaimCheck c = claim(2, "7", "the response decreases as the mass ratio increases");
  judgeEach(c, data, {"fig7"},
            [](const std::vector<CurveSeries>& all) -> std::optional<FigureVerdict> {
              return fallsAtMostLengths(sortedBy(all, "particles.mass_ratio"));
            },
            "", "needs fig7");
  return c;
}

}  // namespace granudamp

#include "claim_judging.hpp"
#include "findings.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// "L = 78 mm (6a) 37.0 [35.0, 39.0] over 4 periods"
std::string countText(const std::string& figure, const FloorCount& f) {
  std::string text = "L = " + formatFixed(1e3 * f.length, 0) + " mm (" + figure.substr(3) + ") " +
                     formatFixed(f.count.value, 1);
  if (!f.count.exists()) return text + " (no interval: fewer than 2 whole periods)";
  return text + " [" + formatFixed(f.count.low, 1) + ", " + formatFixed(f.count.high, 1) +
         "] over " + std::to_string(f.periods) + " periods";
}

}  // namespace

ClaimCheck floorContactsGrowWithLength(const ReproductionData& data) {
  ClaimCheck c = claim(7, "6", "more particles touch the cavity floor as the cavity gets longer");
  const auto a = data.floorContacts.find("fig6a"), b = data.floorContacts.find("fig6b");
  if (a == data.floorContacts.end() || b == data.floorContacts.end()) {
    c.evidence = "needs fig6a and fig6b";
    return c;
  }
  // Figure 6(a)'s cavity is the longer (78 mm against 58).
  const FloorCount& longer = a->second;
  const FloorCount& shorter = b->second;
  Tally t;
  t.add(below(shorter.count, longer.count),
        separatingPrecision(shorter.count.value, longer.count.value));
  c.evidence = "particles on the floor over the recorded frames [" + confidenceLabel(kConfidence) +
               " interval, a period a batch]: " + countText(a->first, longer) + ", " +
               countText(b->first, shorter);
  setVerdict(c, t, kConfidence);
  return c;
}

}  // namespace granudamp

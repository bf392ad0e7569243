#include "point_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "code_version.hpp"
#include "record_cache.hpp"
#include "study_schema.hpp"

namespace granudamp {

using nlohmann::json;

std::string contentKey(const json& identity) {
  const std::string text = json{{"identity", identity}, {"code", GRANUDAMP_CODE_VERSION}}.dump();
  const std::uint64_t hash = fnv1a(text.data(), text.size());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

int independentStarts(const StudyPlan& plan, const LoadedCase& point) {
  // A free decay is one run (no steady state to pool), as is a system without a bed.
  const bool pooled = point.derived.particleCount > 0 &&
                      point.scene.excitation.mode != ExcitationMode::Free;
  return pooled ? plan.steadyState.starts : 1;
}

SteadyStateSettings perStartSettings(const SteadyStateSettings& study, int starts) {
  SteadyStateSettings one = study;
  one.precision = std::min(0.5, study.precision * std::sqrt(static_cast<double>(starts)));
  one.starts = 1;
  return one;
}

std::string pointKey(const json& resolvedCase, const SteadyStateSettings& s,
                     const std::string& startKey) {
  json identity = {{"case", resolvedCase}, {"steady_state", steadyStateJson(s)}, {"start", startKey}};
  // A characterization's point measures more than the same prescribed run of another study.
  if (s.resolveBedForce) identity["resolve_bed_force"] = true;
  return contentKey(identity);
}

std::string studyFingerprint(const StudyPlan& plan) {
  return contentKey({{"study", plan.resolved}, {"base", plan.baseCase}});
}

}  // namespace granudamp

#include "run_warnings.hpp"

#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// The pair and wall coefficients of the case's first species, with the stiffnesses given (or
// not, `fromMaterials`: eq. (6) and (7) from the materials' E and nu).
struct Coefficients {
  PairCoefficients pair, wall;
};
Coefficients coefficients(const LoadedCase& loaded, bool fromMaterials) {
  const Scene& s = loaded.scene;
  const Species& sp = s.species.front();
  const double m = loaded.derived.particleMass;
  return {makePairCoefficients(sp.radius, m, sp.material, sp.radius, m, sp.material, s.contact,
                               fromMaterials ? std::nullopt : s.contact.stiffnessParticle),
          makePairCoefficients(sp.radius, m, sp.material, kInfinite, kInfinite, s.cavity.material,
                               s.contact, fromMaterials ? std::nullopt : s.contact.stiffnessWall)};
}

// The approach speed of an elastic Hertz impact whose peak overlap is `overlap`: the
// inverse of hertzPeakOverlap (1/2 m v^2 = 2/5 kn delta^2.5).
double speedForOverlap(const PairCoefficients& c, double overlap) {
  return std::sqrt(0.8 * c.kn * std::pow(overlap, 2.5) / c.effMass);
}

std::string percent(double fraction) { return formatValue(100.0 * fraction, 3) + "%"; }

void addOverlapWarning(const RunFacts& facts, std::vector<RunWarning>& out) {
  if (facts.maxOverlapRatio > kHertzOverlapLimit) {
    out.push_back({"hertz_overlap",
                   "the largest overlap is " + percent(facts.maxOverlapRatio) +
                       " of a radius, above " + percent(kHertzOverlapLimit) +
                       ": Hertz's law is a small-strain law, and its forces are not to be "
                       "trusted there (a stiffer contact keeps overlaps small)",
                   facts.maxOverlapRatio, kHertzOverlapLimit});
  }
}

// The impact speed the largest overlap means, and its contact time in steps: the step rule
// applied to the speeds the run met, not to time.impact_speed's guess.
void addStepsPerContactWarning(const LoadedCase& loaded, const RunFacts& facts,
                               std::vector<RunWarning>& out) {
  if (loaded.derived.particleCount > 0 && facts.maxOverlapRatio > 0.0) {
    const Coefficients c = coefficients(loaded, false);
    const double overlap = facts.maxOverlapRatio * loaded.scene.species.front().radius;
    double contactTime = INFINITY, speed = 0.0;
    for (const PairCoefficients* k : {&c.pair, &c.wall}) {
      const double v = speedForOverlap(*k, overlap);
      const double t = hertzContactTime(k->kn, k->effMass, v);
      if (t < contactTime) contactTime = t, speed = v;
    }
    const double steps = contactTime / loaded.scene.time.step;
    if (steps < facts.leastStepsPerContact) {
      out.push_back({"steps_per_contact",
                     "the largest overlap means impacts of about " + formatValue(speed, 3) +
                         " m/s (time.impact_speed assumed " +
                         formatValue(loaded.resolved["time"]["impact_speed"].get<double>(), 3) +
                         " m/s), whose Hertz contact time " + formatValue(contactTime, 3) +
                         " s is " + formatValue(steps, 3) + " steps, fewer than " +
                         formatValue(facts.leastStepsPerContact) +
                         " (50 are accurate): set time.impact_speed to " + formatValue(speed, 2) +
                         " or time.step smaller",
                     steps, facts.leastStepsPerContact});
    }
  }
}

void addEnergyBalanceWarning(const RunFacts& facts, std::vector<RunWarning>& out) {
  const double error = std::abs(facts.energyBalanceError);
  if (error > facts.energyBalanceLimit) {
    out.push_back({"energy_balance",
                   "the energy balance is off by " + percent(error) + " of the work put in, above " +
                       percent(facts.energyBalanceLimit) +
                       ": the step is too coarse for the forces (a smaller time.step)",
                   error, facts.energyBalanceLimit});
  }
}

// A stiffness given in the case against what the named materials' E and nu give.
void addStiffnessWarnings(const LoadedCase& loaded, std::vector<RunWarning>& out) {
  if (loaded.derived.particleCount <= 0) return;  // no species to take the coefficients of
  const Coefficients given = coefficients(loaded, false), material = coefficients(loaded, true);
  const struct {
    const char* key;
    bool set;
    double given, material;
  } stiffnesses[] = {
      {"contact.stiffness_particle", loaded.scene.contact.stiffnessParticle.has_value(),
       given.pair.kn, material.pair.kn},
      {"contact.stiffness_wall", loaded.scene.contact.stiffnessWall.has_value(), given.wall.kn,
       material.wall.kn},
  };
  for (const auto& k : stiffnesses) {
    const double ratio = k.given / k.material;
    if (!k.set || (ratio <= kStiffnessMaterialFactor && ratio >= 1.0 / kStiffnessMaterialFactor)) {
      continue;
    }
    out.push_back({"stiffness_material",
                   std::string(k.key) + " " + formatValue(k.given, 3) + " N/m^1.5 is " +
                       formatValue(ratio, 3) + " times what the materials' E and nu give (" +
                       formatValue(k.material, 3) +
                       ", eq. (6)/(7)): the contact is not the material named (remove the "
                       "key to use the material's)",
                   ratio, kStiffnessMaterialFactor});
  }
}

void addEscapeWarning(const RunFacts& facts, std::vector<RunWarning>& out) {
  if (facts.particlesOutside > 0) {
    out.push_back({"particles_escaped",
                   std::to_string(facts.particlesOutside) + " particles left the cavity",
                   static_cast<double>(facts.particlesOutside), 0.0});
  }
}

void addPrecisionWarning(const RunFacts& facts, std::vector<RunWarning>& out) {
  if (facts.reachedPrecision && !*facts.reachedPrecision) {
    out.push_back({"not_precise",
                   "the point did not reach its precision: its r.m.s. is known to +-" +
                       percent(facts.relativeHalfWidth) + ", asked +-" + percent(facts.precision) +
                       " (a longer steady_state.max_time)",
                   facts.relativeHalfWidth, facts.precision});
  }
}

}  // namespace

std::vector<RunWarning> runWarnings(const LoadedCase& loaded, const RunFacts& facts) {
  std::vector<RunWarning> out;
  addOverlapWarning(facts, out);
  addStepsPerContactWarning(loaded, facts, out);
  addEnergyBalanceWarning(facts, out);
  addStiffnessWarnings(loaded, out);
  addEscapeWarning(facts, out);
  addPrecisionWarning(facts, out);
  return out;
}

nlohmann::json warningsJson(const std::vector<RunWarning>& warnings) {
  nlohmann::json out = nlohmann::json::array();
  for (const RunWarning& w : warnings) {
    out.push_back({{"code", w.code}, {"message", w.message}, {"value", w.value}, {"limit", w.limit}});
  }
  return out;
}

}  // namespace granudamp

#pragma once
// The checks after each force evaluation, and the diagnoses they throw: what went wrong in
// the engine's terms, the numbers that explain it, and the remedy (SimulationError).
#include "particle_store.hpp"
#include "primary_state.hpp"
#include "scene.hpp"
#include "simulation_error.hpp"
#include "step_context.hpp"

namespace granudamp {

// Where in the run a check is made.
struct CheckPoint {
  bool settling;      // the phase: settling, or the excitation
  const char* stage;  // the step stage whose results are checked
  long step;          // global step index
  double time;        // s since the phase began
};


// Throw SimulationError when the primary, or a particle, holds a non-finite value; the
// second names the particle whose own state holds it first.
void checkPrimaryFinite(const CheckPoint& at, const PrimaryState& primary,
                        const SettingNames& names);
void checkParticlesFinite(const CheckPoint& at, const ParticleStore& particles, bool rotation,
                          const SettingNames& names);

// Whether the evaluation's worst overlap is above the scene's limit; checkOverlap throws
// SimulationError then.
inline bool overlapTooLarge(const StepContext& context, const Scene& scene) {
  return context.worst.ratio > scene.limits.maxOverlapRatio;
}
void checkOverlap(const CheckPoint& at, const StepContext& context, const Scene& scene);

// The remedy in words, naming the settings as the scene's author does.
std::string describeRemedy(const Remedy& remedy, const SettingNames& names);

}  // namespace granudamp

#pragma once
// The state a point hands to the next point of a continuation chain, and its byte format.
#include <span>
#include <vector>

#include "particle_store.hpp"

namespace granudamp {

class World;

// Particles in the cavity frame, in placement order, and the cavity's displacement and
// velocity; a structure of several modes also each mode's q and q'.
struct ContinuationState {
  std::vector<double> position, velocity, angularVelocity;  // 3 per particle
  double cavityPosition = 0.0, cavityVelocity = 0.0;
  std::vector<double> modePosition, modeVelocity;  // one a mode; empty: one mode (the cavity's)

  std::vector<unsigned char> toBytes() const;
  // Throws std::invalid_argument on a truncated or foreign buffer.
  static ContinuationState fromBytes(std::span<const unsigned char> bytes);
};

// Puts a state's particles into freshly placed ones (the same particles, by id).
// Throws std::invalid_argument when the counts differ.
void applyContinuation(const ContinuationState& state, ParticleStore& particles);
// The world's state now, particles in the cavity frame.
ContinuationState captureContinuation(const World& world);

}  // namespace granudamp

#pragma once
// Initial state: particles on a jittered close-packed lattice inside the cavity, without overlap.
#include "particle_store.hpp"
#include "scene.hpp"

namespace granudamp {

// Lattice sites available for particles of the largest radius in the scene's cavity.
int placementCapacity(const CavityGeometry& cavity, double maxRadius);

// Fills the lattice layer by layer from the floor up, each site jittered by the seed.
// Throws std::invalid_argument when the particles do not fit.
ParticleStore placeParticles(const Scene& scene);

}  // namespace granudamp

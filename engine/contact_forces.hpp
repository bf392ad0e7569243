#pragma once
// The contact stages of a step: the pair loop over the neighbour list and the wall loop, each
// specialized at compile time for the scene's contact model (one std::visit per stage).
#include <variant>

#include "contact_kernel.hpp"
#include "step_context.hpp"

namespace granudamp {

// The model the settings call for: friction 0 means no tangential force and no rotation.
AnyContactModel selectContactModel(const ContactSettings& contact);
bool rotates(const AnyContactModel& model);

// Adds the particle-particle contact forces and torques with `kernel` (laneKernel of
// `model`); raises context.worst.
void addPairForces(const AnyContactModel& model, LaneKernel kernel, StepContext& context);
// Adds the particle-wall contact forces and torques; raises context.worst and sets
// context.wallForceX.
void addWallForces(const AnyContactModel& model, LaneKernel kernel, StepContext& context);

}  // namespace granudamp

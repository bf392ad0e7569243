#pragma once
// The contact stages of a step: the pairs of the neighbour list and the walls, the contact
// law specialized at compile time for the scene's contact model (one std::visit per stage).
// They write every contact's force where the contact is (its push, contact_stage.hpp) and
// touch no particle; each particle then sums its pushes (particle_pass.hpp), so that no two
// threads write one particle and any team gives the one-thread bits.
#include <variant>

#include "contact_kernel.hpp"
#include "step_context.hpp"

namespace granudamp {

// The model the settings call for: friction 0 means no tangential force and no rotation.
AnyContactModel selectContactModel(const ContactSettings& contact);

// The particle-particle contacts with `kernels` (stageKernels of `model`); raises
// context.worst and books their dissipation.
void addPairContacts(const AnyContactModel& model, const StageKernels& kernels,
                     StepContext& context);
// The particle-wall contacts; raises context.worst, books their dissipation and sets
// context.wallForceX.
void addWallContacts(const AnyContactModel& model, const StageKernels& kernels,
                     StepContext& context);

}  // namespace granudamp

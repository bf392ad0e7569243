#pragma once
// Which terms of the contact law a scene uses, as types: the stages and the kernel are
// specialized for each, so a term a scene does not use costs nothing.
#include <variant>

namespace granudamp {

enum class TangentialModel {
  None,     // frictionless: no tangential force, no rotation integrated
  Mindlin,  // history spring (Mindlin no-slip stiffness) capped by Coulomb, eq. (9) made well-posed
  Sliding,  // the paper's eq. (9), regularized below slipVelocity
};

// The contact law's arithmetic: double (the reference), or single precision for the kernel
// with double positions, velocities, histories and sums (GPU DEM codes' split; a rung of
// the speed-against-error ladder, contact.precision).
enum class ForcePrecision { Double, Single };

// Compile-time model: which terms a scene uses (specialized at setup, no per-contact branch).
// Rotation needs a tangential force to drive it; without rotation the tangential force still
// acts on the centres (a cheaper, rougher model, for the speed-against-error ladder).
template <bool Damping, TangentialModel Tangential, bool Rotation = Tangential != TangentialModel::None>
struct ContactModel {
  static_assert(!Rotation || Tangential != TangentialModel::None, "rotation needs friction");
  static constexpr bool kDamping = Damping;
  static constexpr TangentialModel kTangential = Tangential;
  static constexpr bool kRotation = Rotation;
};

using AnyContactModel = std::variant<ContactModel<false, TangentialModel::None>,
                                     ContactModel<true, TangentialModel::None>,
                                     ContactModel<false, TangentialModel::Mindlin>,
                                     ContactModel<true, TangentialModel::Mindlin>,
                                     ContactModel<false, TangentialModel::Sliding>,
                                     ContactModel<true, TangentialModel::Sliding>,
                                     ContactModel<false, TangentialModel::Mindlin, false>,
                                     ContactModel<true, TangentialModel::Mindlin, false>,
                                     ContactModel<false, TangentialModel::Sliding, false>,
                                     ContactModel<true, TangentialModel::Sliding, false>>;

// Whether the model integrates spins (defined in a portable unit: no inline function here).
bool rotates(const AnyContactModel& model);

}  // namespace granudamp

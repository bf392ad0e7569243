// The contact law's lanes for any processor of the target (SSE2 on x86-64).
#define GRANUDAMP_LANE_ISA portable_isa
#include "contact_lanes_kernel.hpp"
#include "contact_stage_kernel.hpp"

namespace granudamp::lane_isa {
const KernelTables& portable() { return portable_isa::kKernels; }
const StageTables& portableStages() { return portable_isa::kStages; }
}  // namespace granudamp::lane_isa

// The contact law's lanes for AVX-512 (8 doubles a vector); compiled with -mavx512f and
// chosen at run time only on processors that have it.
#define GRANUDAMP_LANE_ISA avx512_isa
#include "contact_lanes_kernel.hpp"
#include "contact_stage_kernel.hpp"

namespace granudamp::lane_isa {
const KernelTables& avx512() { return avx512_isa::kKernels; }
const StageTables& avx512Stages() { return avx512_isa::kStages; }
}  // namespace granudamp::lane_isa

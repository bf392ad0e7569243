// The contact law's lanes for AVX-512 (8 doubles a vector); compiled with -mavx512f and
// chosen at run time only on processors that have it.
#define GRANUDAMP_LANE_ISA avx512_isa
#include "contact_lanes_kernel.hpp"

namespace granudamp::lane_isa {
const KernelTables& avx512() { return avx512_isa::kKernels; }
}  // namespace granudamp::lane_isa

#include "contact_lanes.hpp"

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace granudamp {

namespace {

bool useAvx512() {
#if defined(GRANUDAMP_HAVE_AVX512)
  const char* asked = std::getenv("GRANUDAMP_ISA");
  if (asked != nullptr && std::strcmp(asked, "portable") == 0) return false;
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

const lane_isa::KernelTables& kernels() {
#if defined(GRANUDAMP_HAVE_AVX512)
  static const lane_isa::KernelTables& tables =
      useAvx512() ? lane_isa::avx512() : lane_isa::portable();
#else
  static const lane_isa::KernelTables& tables = lane_isa::portable();
#endif
  return tables;
}

}  // namespace

LaneKernel laneKernel(const AnyContactModel& model, ForcePrecision precision) {
  return kernels()[static_cast<std::size_t>(precision)][model.index()];
}

const char* laneIsa() { return &kernels() == &lane_isa::portable() ? "portable" : "avx512"; }

}  // namespace granudamp

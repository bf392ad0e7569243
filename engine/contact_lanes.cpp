#include "contact_lanes.hpp"

#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "contact_stage.hpp"

namespace granudamp {

namespace {

#if defined(GRANUDAMP_HAVE_AVX512)
// Once: whether this processor has AVX-512 and nobody asked for the portable kernels.
bool avx512Chosen() {
  static const bool chosen = [] {
    const char* asked = std::getenv("GRANUDAMP_ISA");
    if (asked != nullptr && std::strcmp(asked, "portable") == 0) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  return chosen;
}
#endif

const lane_isa::KernelTables& kernels() {
#if defined(GRANUDAMP_HAVE_AVX512)
  if (avx512Chosen()) return lane_isa::avx512();
#endif
  return lane_isa::portable();
}

const lane_isa::StageTables& stages() {
#if defined(GRANUDAMP_HAVE_AVX512)
  if (avx512Chosen()) return lane_isa::avx512Stages();
#endif
  return lane_isa::portableStages();
}

}  // namespace

bool rotates(const AnyContactModel& model) {
  return std::visit([](auto m) { return decltype(m)::kRotation; }, model);
}

LaneKernel laneKernel(const AnyContactModel& model, ForcePrecision precision) {
  return kernels()[static_cast<std::size_t>(precision)][model.index()];
}

StageKernels stageKernels(const AnyContactModel& model, ForcePrecision precision) {
  const lane_isa::StageTables& s = stages();
  const auto table = static_cast<std::size_t>(precision);
  const std::size_t rotation = rotates(model) ? 1 : 0;
  return StageKernels{s.pairs[table][model.index()], s.walls[table][model.index()],
                      s.advance[rotation], s.finish[rotation]};
}

const char* laneIsa() { return &kernels() == &lane_isa::portable() ? "portable" : "avx512"; }

}  // namespace granudamp

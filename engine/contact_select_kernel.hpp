#pragma once
// Which contacts a step evaluates: the pair entries and the wall slots of a stage's particles.
// Part of the contact stages on lanes (contact_stage_kernel.hpp, whose rules hold here).
#include "contact_stage.hpp"
#if defined(__AVX512F__)
#include "lane_moves_avx512.hpp"
#endif

#ifndef GRANUDAMP_LANE_ISA
#error "define GRANUDAMP_LANE_ISA before including contact_select_kernel.hpp"
#endif

namespace granudamp::GRANUDAMP_LANE_ISA {

inline constexpr int kVector = 8;  // doubles a vector (AVX-512)

// An entry is evaluated while its spheres overlap or while it was in contact (then it ends).
// A NaN distance is evaluated too (the step's checks then name it). Without branches: whether
// a pair is in contact is too random to predict.
inline int selectPairs(const ParticleColumns& p, const PairColumns& c, int begin, int end,
                       int* active) {
  const double* x = p.position;
  const double* radius = p.radius;
  const int* first = c.first;
  const int* second = c.second;
  const unsigned char* touching = c.touching;
  int count = 0;
  int k = begin;
#if defined(__AVX512F__)
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; k + kVector <= end; k += kVector) {
    V8 xi[3], xj[3];
    loadTriples(x, first + k, xi[0], xi[1], xi[2]);
    loadTriples(x, second + k, xj[0], xj[1], xj[2]);
    const V8 dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
    const V8 reach = loadScattered(radius, first + k) + loadScattered(radius, second + k);
    const __mmask8 near = _mm512_cmp_pd_mask(dx * dx + dy * dy + dz * dz, reach * reach, _CMP_NGE_UQ);
    const __m128i flags = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(touching + k));
    const __mmask8 chosen = static_cast<__mmask8>(near | _mm_test_epi8_mask(flags, flags));
    const __m256i entries =
        _mm256_maskz_compress_epi32(chosen, _mm256_add_epi32(lane, _mm256_set1_epi32(k)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(active + count), entries);
    count += __builtin_popcount(chosen);
  }
#endif
  for (; k < end; ++k) {
    const int i = first[k], j = second[k];
    const double dx = x[3 * j] - x[3 * i];
    const double dy = x[3 * j + 1] - x[3 * i + 1];
    const double dz = x[3 * j + 2] - x[3 * i + 2];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    const double reach = radius[i] + radius[j];
    active[count] = k;
    count += !(dist2 >= reach * reach) | (touching[k] != 0);
  }
  return count;
}

// Wall w of particle i is evaluated while the sphere crosses its plane or while it touched it.
inline int selectWallsOf(const ParticleColumns& p, const WallColumns& walls, int i, int* active,
                         int count, char* outside) {
  const double r = p.radius[i];
  for (int wall = 0; wall < 6; ++wall) {
    const int axis = wall / 2;
    const double at = p.position[3 * i + axis] - walls.offset[axis];
    const double gap = wall % 2 == 1 ? walls.extent[axis] - at : at;  // t in eq. (5)
    if (gap >= r && !(walls.touching[i] & (1u << wall))) continue;
    if (gap < 0.0) outside[i] = 1;
    active[count++] = 8 * i + wall;  // contact_stage.hpp: wall w of particle i
  }
  return count;
}

inline int selectWalls(const ParticleColumns& p, const WallColumns& walls, int begin, int end,
                       int* active, char* outside) {
  int count = 0;
  int i = begin;
#if defined(__AVX512F__)
  // Eight particles at a time: most touch no wall, and those that do go one by one.
  for (; i + kVector <= end; i += kVector) {
    V8 at[3];
    deinterleave(loadBlock(p.position + 3 * i), at[0], at[1], at[2]);
    const V8 r = _mm512_loadu_pd(p.radius + i);
    const __m128i flags = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(walls.touching + i));
    unsigned any = _mm_test_epi8_mask(flags, flags) & 0xffu;
    for (int axis = 0; axis < 3; ++axis) {
      const V8 low = at[axis] - _mm512_set1_pd(walls.offset[axis]);
      const V8 high = _mm512_set1_pd(walls.extent[axis]) - low;
      any |= _mm512_cmp_pd_mask(low, r, _CMP_NGE_UQ) | _mm512_cmp_pd_mask(high, r, _CMP_NGE_UQ);
    }
    for (unsigned m = any; m != 0; m &= m - 1) {
      count = selectWallsOf(p, walls, i + __builtin_ctz(m), active, count, outside);
    }
  }
#endif
  for (; i < end; ++i) count = selectWallsOf(p, walls, i, active, count, outside);
  return count;
}

}  // namespace granudamp::GRANUDAMP_LANE_ISA

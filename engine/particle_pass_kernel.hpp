#pragma once
// The particles' passes (particle_pass.hpp). The arithmetic is elementwise and in the order
// of the loops they replaced, so every instruction set gives the same bits. A particle's
// three components are one `Triple` (three doubles, or a 256-bit vector whose fourth lane is
// 0) where a particle is handled alone (its sums over its contacts); with AVX-512 the kicks,
// the drift and the tests run on eight particles at a time over the columns as they lie
// (24 doubles, three vectors), without the masked stores of one particle at a time, which
// stall the next particle's loads on this processor. Included only by the kernel's units.
#include <cmath>

#include "particle_pass.hpp"

namespace granudamp::GRANUDAMP_LANE_ISA {

struct Scalars {
  double x, y, z;
};
inline Scalars load3(const Scalars*, const double* p) { return {p[0], p[1], p[2]}; }
inline Scalars loadPadded(const Scalars* t, const double* p) { return load3(t, p); }
inline Scalars zero3(const Scalars*) { return {0.0, 0.0, 0.0}; }
inline Scalars triple(const Scalars*, const double* xyz) { return {xyz[0], xyz[1], xyz[2]}; }
inline Scalars operator+(Scalars a, Scalars b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Scalars operator-(Scalars a, Scalars b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Scalars operator*(double s, Scalars a) { return {s * a.x, s * a.y, s * a.z}; }
inline Scalars operator*(Scalars a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline void store3(double* p, Scalars a) {
  p[0] = a.x;
  p[1] = a.y;
  p[2] = a.z;
}
inline bool finite(Scalars a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

#if defined(__AVX512F__)
struct Wide {  // x, y, z, 0
  __m256d v;
};
inline Wide loadPadded(const Wide*, const double* p) { return {_mm256_loadu_pd(p)}; }
inline Wide zero3(const Wide*) { return {_mm256_setzero_pd()}; }
inline Wide triple(const Wide*, const double* xyz) {
  return {_mm256_setr_pd(xyz[0], xyz[1], xyz[2], 0.0)};
}
inline Wide operator+(Wide a, Wide b) { return {_mm256_add_pd(a.v, b.v)}; }
inline Wide operator-(Wide a, Wide b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline Wide operator*(double s, Wide a) { return {_mm256_mul_pd(_mm256_set1_pd(s), a.v)}; }
inline Wide operator*(Wide a, double s) { return {_mm256_mul_pd(a.v, _mm256_set1_pd(s))}; }
#endif

// One particle: the first half kick and the drift; whether it moved past half the skin.
template <bool Rotation>
inline bool advanceOne(const ParticleAdvance& s, int i) {
  const Scalars* as = nullptr;
  const int i3 = 3 * i;
  const Scalars v =
      load3(as, s.velocity + i3) + s.halfStep * (load3(as, s.force + i3) * s.invMass[i]);
  store3(s.velocity + i3, v);
  if constexpr (Rotation) {
    store3(s.spin + i3, load3(as, s.spin + i3) +
                            s.halfStep * (load3(as, s.torque + i3) * s.invInertia[i]));
  }
  const Scalars x = load3(as, s.position + i3) + s.step * v;
  store3(s.position + i3, x);
  if (s.positionAtBuild == nullptr) return false;
  const Scalars d = x - load3(as, s.positionAtBuild + i3) - Scalars{s.shiftX, 0.0, 0.0};
  return d.x * d.x + d.y * d.y + d.z * d.z > s.limit;
}

// One particle's force and torque: gravity, then its pairs' pushes in the order a
// contact-by-contact loop over the rows adds them (as the second of a pair, row by row; then
// its own row's sum), then its walls' sum.
template <bool Rotation, class T>
[[gnu::always_inline]] inline void sumOne(const ParticleFinish& s, int i, T& force, T& torque) {
  const T* as = nullptr;
  const double r = s.radius[i];
  force = triple(as, s.gravity) * s.mass[i];
  torque = zero3(as);
  for (int q = s.incomingOffsets[i]; q < s.incomingOffsets[i + 1]; ++q) {
    const double* push = s.pushIncoming + kPushDoubles * q;
    force = force - loadPadded(as, push);
    if constexpr (Rotation) torque = torque + r * loadPadded(as, push + 4);
  }
  T rowForce = zero3(as), rowTorque = zero3(as);
  for (int k = s.rowOffsets[i]; k < s.rowOffsets[i + 1]; ++k) {
    const double* push = s.pairPush + kPushDoubles * k;
    rowForce = rowForce + loadPadded(as, push);
    if constexpr (Rotation) rowTorque = rowTorque + r * loadPadded(as, push + 4);
  }
  force = force + rowForce;
  torque = torque + rowTorque;
  if (const unsigned bits = s.wallTouching[i]; bits != 0) {
    T wallForce = zero3(as), wallTorque = zero3(as);
    for (int wall = 0; wall < 6; ++wall) {
      if (!(bits & (1u << wall))) continue;
      const double* push = s.wallPush + kPushDoubles * (6 * i + wall);
      wallForce = wallForce + loadPadded(as, push);
      if constexpr (Rotation) wallTorque = wallTorque + r * loadPadded(as, push + 4);
    }
    force = force + wallForce;
    torque = torque + wallTorque;
  }
}

// One particle whose force and torque are in place: the check, then the second half kick.
template <bool Rotation>
inline bool kickOne(const ParticleFinish& s, int i) {
  const Scalars* as = nullptr;
  const int i3 = 3 * i;
  const Scalars force = load3(as, s.force + i3), spin = load3(as, s.spin + i3);
  if (!(finite(load3(as, s.position + i3)) && finite(force) && finite(spin))) return false;
  if (s.halfStep == 0.0) return true;
  store3(s.velocity + i3, load3(as, s.velocity + i3) + s.halfStep * (force * s.invMass[i]));
  if constexpr (Rotation) {
    store3(s.spin + i3, spin + s.halfStep * (load3(as, s.torque + i3) * s.invInertia[i]));
  }
  return true;
}

#if defined(__AVX512F__)
// A value a particle (8 of them) spread over its three components.
inline Block spread(const double* perParticle) {
  const V8 m = _mm512_loadu_pd(perParticle);
  return {{_mm512_permutexvar_pd(_mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2), m),
           _mm512_permutexvar_pd(_mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5), m),
           _mm512_permutexvar_pd(_mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7), m)}};
}
// a + h (b * c), component by component (the kick's order).
inline Block kicked(const Block& a, double h, const Block& b, const Block& c) {
  const V8 hv = _mm512_set1_pd(h);
  Block out;
  for (int k = 0; k < 3; ++k) out.v[k] = a.v[k] + hv * (b.v[k] * c.v[k]);
  return out;
}
// Lane mask of the eight particles with a non-finite component in `b`.
inline __mmask8 nonFinite(const Block& b) {
  // fpclass 0x99: quiet or signalling NaN, +inf, -inf; component c of particle m is bit
  // 3 m + c of the block's 24.
  const unsigned bits = _mm512_fpclass_pd_mask(b.v[0], 0x99) |
                        (unsigned{_mm512_fpclass_pd_mask(b.v[1], 0x99)} << 8) |
                        (unsigned{_mm512_fpclass_pd_mask(b.v[2], 0x99)} << 16);
  unsigned particles = 0;
  for (int m = 0; m < 8; ++m) particles |= ((bits >> (3 * m)) & 7u) != 0 ? 1u << m : 0u;
  return static_cast<__mmask8>(particles);
}
// (x^2 + y^2) + z^2 of each of the eight particles.
inline V8 squaredNorms(const Block& d) {
  Block s;
  for (int k = 0; k < 3; ++k) s.v[k] = d.v[k] * d.v[k];
  V8 x, y, z;
  deinterleave(s, x, y, z);
  return x + y + z;
}
#endif

template <bool Rotation>
bool advanceParticles(const ParticleAdvance& s, int begin, int end) {
  bool moved = false;
  int i = begin;
#if defined(__AVX512F__)
  const V8 zero = _mm512_setzero_pd(), shiftX = _mm512_set1_pd(s.shiftX);
  // The cavity's shift along x: the first component of each particle.
  const Block shift = {{_mm512_mask_blend_pd(0x49, zero, shiftX),
                        _mm512_mask_blend_pd(0x92, zero, shiftX),
                        _mm512_mask_blend_pd(0x24, zero, shiftX)}};
  const V8 limit = _mm512_set1_pd(s.limit), step = _mm512_set1_pd(s.step);
  for (; i + 8 <= end; i += 8) {
    const int i3 = 3 * i;
    const Block v = kicked(loadBlock(s.velocity + i3), s.halfStep, loadBlock(s.force + i3),
                           spread(s.invMass + i));
    storeBlock(s.velocity + i3, v);
    if constexpr (Rotation) {
      storeBlock(s.spin + i3, kicked(loadBlock(s.spin + i3), s.halfStep,
                                     loadBlock(s.torque + i3), spread(s.invInertia + i)));
    }
    Block x = loadBlock(s.position + i3);
    for (int k = 0; k < 3; ++k) x.v[k] = x.v[k] + step * v.v[k];
    storeBlock(s.position + i3, x);
    if (s.positionAtBuild != nullptr) {
      const Block at = loadBlock(s.positionAtBuild + i3);
      Block d;
      for (int k = 0; k < 3; ++k) d.v[k] = x.v[k] - at.v[k] - shift.v[k];
      moved |= _mm512_cmp_pd_mask(squaredNorms(d), limit, _CMP_GT_OQ) != 0;
    }
  }
#endif
  for (; i < end; ++i) moved |= advanceOne<Rotation>(s, i);
  return moved;
}

template <bool Rotation>
bool finishParticles(const ParticleFinish& s, int begin, int end) {
  bool allFinite = true;
  int i = begin;
#if defined(__AVX512F__)
  const Wide* wide = nullptr;
  for (; i + 8 <= end; i += 8) {
    // Each particle's sums into a block (a 256-bit store a particle: the fourth lane is the
    // next particle's first, written after), then the block's check and kick at once.
    alignas(64) double force[25], torque[25];
    for (int m = 0; m < 8; ++m) {
      Wide f = zero3(wide), t = zero3(wide);
      sumOne<Rotation>(s, i + m, f, t);
      _mm256_storeu_pd(force + 3 * m, f.v);
      _mm256_storeu_pd(torque + 3 * m, t.v);
    }
    const int i3 = 3 * i;
    const Block f = loadBlock(force), t = loadBlock(torque);
    storeBlock(s.force + i3, f);
    storeBlock(s.torque + i3, t);
    const Block spin = loadBlock(s.spin + i3);
    if ((nonFinite(loadBlock(s.position + i3)) | nonFinite(f) | nonFinite(spin)) != 0) {
      for (int m = 0; m < 8; ++m) allFinite &= kickOne<Rotation>(s, i + m);
      continue;
    }
    if (s.halfStep == 0.0) continue;
    storeBlock(s.velocity + i3,
               kicked(loadBlock(s.velocity + i3), s.halfStep, f, spread(s.invMass + i)));
    if constexpr (Rotation) {
      storeBlock(s.spin + i3, kicked(spin, s.halfStep, t, spread(s.invInertia + i)));
    }
  }
#endif
  for (; i < end; ++i) {
    Scalars force, torque;
    sumOne<Rotation>(s, i, force, torque);
    store3(s.force + 3 * i, force);
    store3(s.torque + 3 * i, torque);
    allFinite &= kickOne<Rotation>(s, i);
  }
  return allFinite;
}

}  // namespace granudamp::GRANUDAMP_LANE_ISA

#pragma once
// Moving eight contacts' data between the particles' and contacts' columns and the lanes with
// AVX-512: whole records loaded and stored as vectors and transposed in registers. This
// processor's gathers and scatters move 8 doubles in some 7 cycles or more, scattered
// records in two or three instructions each; a 64-byte record is one load. Data movement
// only: no arithmetic, so the bits are those of the portable kernel's indexed copies.
// Included only by the AVX-512 kernel unit (contact_stage_kernel.hpp).
#include <immintrin.h>

namespace granudamp::GRANUDAMP_LANE_ISA {

using V8 = __m512d;

// Eight lanes as one value (a template argument: __m512d itself would lose its attributes).
struct Lanes8 {
  V8 v;
};
inline Lanes8 operator+(Lanes8 a, Lanes8 b) { return {a.v + b.v}; }
inline Lanes8 operator-(Lanes8 a, Lanes8 b) { return {a.v - b.v}; }
inline Lanes8 operator*(Lanes8 a, Lanes8 b) { return {a.v * b.v}; }
inline Lanes8 operator/(Lanes8 a, Lanes8 b) { return {a.v / b.v}; }
inline Lanes8& operator+=(Lanes8& a, Lanes8 b) { return a = a + b; }

// Rows 0..7 of an 8 x 8 block (eight records of 8 doubles) into its columns, in place.
[[gnu::always_inline]] inline void transpose8(V8 (&r)[8]) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  V8 t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);
    t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);
  }
  // u: columns (c, c + 4) of rows 0-3 (k = 0, 1) and of rows 4-7 (k = 2, 3).
  for (int k = 0; k < 2; ++k) {
    const int s = 4 * k;
    u[s] = _mm512_permutex2var_pd(t[s], lo, t[s + 2]);          // columns 0, 4
    u[s + 1] = _mm512_permutex2var_pd(t[s + 1], lo, t[s + 3]);  // 1, 5
    u[s + 2] = _mm512_permutex2var_pd(t[s], hi, t[s + 2]);      // 2, 6
    u[s + 3] = _mm512_permutex2var_pd(t[s + 1], hi, t[s + 3]);  // 3, 7
  }
  for (int c = 0; c < 4; ++c) {
    r[c] = _mm512_shuffle_f64x2(u[c], u[c + 4], 0x44);
    r[c + 4] = _mm512_shuffle_f64x2(u[c], u[c + 4], 0xee);
  }
}

// Records at base + 8 index[l] (64 bytes each), lanes 0..7, as 8 columns.
[[gnu::always_inline]] inline void loadRecords(const double* base, const int* index,
                                               V8 (&column)[8]) {
  for (int l = 0; l < 8; ++l) column[l] = _mm512_loadu_pd(base + 8 * index[l]);
  transpose8(column);
}

// Records 0 .. count-1 (rows: transpose8 of the columns) to base + 8 index[l].
[[gnu::always_inline]] inline void storeRecords(double* base, const int* index, int count,
                                                const V8 (&record)[8]) {
  for (int l = 0; l < count; ++l) _mm512_storeu_pd(base + 8 * index[l], record[l]);
}

// x, y, z of eight particles (three doubles at base + 3 index[l]) as three vectors.
[[gnu::always_inline]] inline void loadTriples(const double* base, const int* index, V8& x,
                                               V8& y, V8& z) {
  V8 a[4];
  for (int k = 0; k < 4; ++k) {
    const __m256d low = _mm256_maskz_loadu_pd(0x7, base + 3 * index[k]);
    const __m256d high = _mm256_maskz_loadu_pd(0x7, base + 3 * index[k + 4]);
    a[k] = _mm512_insertf64x4(_mm512_castpd256_pd512(low), high, 1);  // x y z 0 of k, k + 4
  }
  const V8 xz01 = _mm512_unpacklo_pd(a[0], a[1]), y01 = _mm512_unpackhi_pd(a[0], a[1]);
  const V8 xz23 = _mm512_unpacklo_pd(a[2], a[3]), y23 = _mm512_unpackhi_pd(a[2], a[3]);
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  // Lanes in the order 0 1 2 3 4 5 6 7: each 256-bit half holds particles k..k+3 of its half.
  x = _mm512_permutex2var_pd(xz01, lo, xz23);
  z = _mm512_permutex2var_pd(xz01, hi, xz23);
  y = _mm512_permutex2var_pd(y01, lo, y23);
}

// One double at base[index[l]] for each lane.
[[gnu::always_inline]] inline V8 loadScattered(const double* base, const int* index) {
  return _mm512_setr_pd(base[index[0]], base[index[1]], base[index[2]], base[index[3]],
                        base[index[4]], base[index[5]], base[index[6]], base[index[7]]);
}

// Eight particles' columns: three vectors each of a 3 x 8 block as it lies in memory.
struct Block {
  V8 v[3];
};
inline Block loadBlock(const double* p) {
  return {{_mm512_loadu_pd(p), _mm512_loadu_pd(p + 8), _mm512_loadu_pd(p + 16)}};
}
inline void storeBlock(double* p, const Block& b) {
  for (int k = 0; k < 3; ++k) _mm512_storeu_pd(p + 8 * k, b.v[k]);
}
// The x, y, z of a block's eight particles as three vectors.
inline void deinterleave(const Block& b, V8& x, V8& y, V8& z) {
  // Components 3 m + c of the block's 24: from the first two vectors, then the third.
  const auto pick = [&b](__m512i fromFirstTwo, __mmask8 fromThird, __m512i inThird) {
    return _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(b.v[0], fromFirstTwo, b.v[1]),
                                      fromThird, inThird, b.v[2]);
  };
  x = pick(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), 0xc0,
           _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 2, 5));
  y = pick(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), 0xe0,
           _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 3, 6));
  z = pick(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), 0xe0,
           _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 4, 7));
}

}  // namespace granudamp::GRANUDAMP_LANE_ISA

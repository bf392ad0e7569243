#pragma once
// A batch's gather, law and scatter: its contacts' geometry, history and coefficients into the
// lanes, the law over them, and the lanes' history and pushes back to the contacts' records.
// Part of the contact stages on lanes (contact_stage_kernel.hpp, whose rules hold here).
#include "contact_lanes_kernel.hpp"
#include "contact_select_kernel.hpp"

namespace granudamp::GRANUDAMP_LANE_ISA {

// The geometry of pair contacts, written once for one lane (double) or a vector of lanes:
// unit normal from i to j, overlap (<= 0: the contact has just ended), and the velocity of
// i's contact point relative to j's (eqs. (4), (10)).
inline double root(double x) { return std::sqrt(x); }
#if defined(__AVX512F__)
inline Lanes8 root(Lanes8 x) { return {_mm512_sqrt_pd(x.v)}; }
#endif

template <class V>
struct LaneGeometry {
  V n[3], delta, v[3];
};

template <bool Rotation, class V>
[[gnu::always_inline]] inline LaneGeometry<V> pairGeometry(const V (&xi)[3], const V (&xj)[3],
                                                           V ri, V rj, const V (&vi)[3],
                                                           const V (&vj)[3], const V (&wi)[3],
                                                           const V (&wj)[3]) {
  LaneGeometry<V> g;
  const V dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
  const V dist = root(dx * dx + dy * dy + dz * dz);
  g.n[0] = dx / dist;
  g.n[1] = dy / dist;
  g.n[2] = dz / dist;
  g.delta = ri + rj - dist;
  for (int a = 0; a < 3; ++a) g.v[a] = vi[a] - vj[a];
  if constexpr (Rotation) {
    const V ax = ri * g.n[0], ay = ri * g.n[1], az = ri * g.n[2];
    const V bx = rj * g.n[0], by = rj * g.n[1], bz = rj * g.n[2];
    g.v[0] += (wi[1] * az - wi[2] * ay) + (wj[1] * bz - wj[2] * by);
    g.v[1] += (wi[2] * ax - wi[0] * az) + (wj[2] * bx - wj[0] * bz);
    g.v[2] += (wi[0] * ay - wi[1] * ax) + (wj[0] * by - wj[1] * bx);
  }
  return g;
}

// A batch's contacts: the record (entry or wall slot) and the particles of each lane, the
// last lane repeated up to a whole vector (so the vector code reads only real contacts).
struct BatchIndex {
  int record[ContactLanes::kWidth], i[ContactLanes::kWidth], j[ContactLanes::kWidth];
  int second[ContactLanes::kWidth];  // pairs: the push's slot for the second particle
};
inline int paddedCount(int count) { return (count + kVector - 1) / kVector * kVector; }

// Lane l's history fields and each lane's force record, in record order: history spring x, y,
// z, tangential force x, y, z, spring energy, damping force; push force x, y, z, 0, arm x, y,
// z, 0.
inline double* historyField(ContactLanes& b, int f) {
  double* fields[kHistoryDoubles] = {b.springX,     b.springY,     b.springZ,
                                     b.tangentialX, b.tangentialY, b.tangentialZ,
                                     b.springEnergy, b.dampingForce};
  return fields[f];
}

// The lanes' history from the records, and the records' history and push from the lanes
// (the arm n x F_t, eq. (11), only where spins turn; zero otherwise).
template <class Model>
[[gnu::always_inline]] inline void loadHistories(const double* history, const BatchIndex& at,
                                                 int count, ContactLanes& b) {
#if defined(__AVX512F__)
  for (int l = 0; l < count; l += kVector) {
    V8 column[kVector];
    loadRecords(history, at.record + l, column);
    for (int f = 0; f < kHistoryDoubles; ++f) _mm512_store_pd(historyField(b, f) + l, column[f]);
  }
#else
  for (int l = 0; l < count; ++l) {
    for (int f = 0; f < kHistoryDoubles; ++f) {
      historyField(b, f)[l] = history[kHistoryDoubles * at.record[l] + f];
    }
  }
#endif
}

// `pushSecond` (pairs; walls: null): the pushes again at the slots at.second.
template <class Model>
[[gnu::always_inline]] inline void storeContacts(ContactLanes& b, const BatchIndex& at,
                                                 int count, double* history, double* push,
                                                 double* pushSecond) {
#if defined(__AVX512F__)
  for (int l = 0; l < count; l += kVector) {
    const int lanes = count - l < kVector ? count - l : kVector;
    V8 column[kVector];
    for (int f = 0; f < kHistoryDoubles; ++f) column[f] = _mm512_load_pd(historyField(b, f) + l);
    transpose8(column);
    storeRecords(history, at.record + l, lanes, column);
    const V8 zero = _mm512_setzero_pd();
    column[0] = _mm512_load_pd(b.forceX + l);
    column[1] = _mm512_load_pd(b.forceY + l);
    column[2] = _mm512_load_pd(b.forceZ + l);
    column[3] = column[7] = column[4] = column[5] = column[6] = zero;
    if constexpr (Model::kRotation) {
      const V8 nx = _mm512_load_pd(b.nx + l), ny = _mm512_load_pd(b.ny + l),
               nz = _mm512_load_pd(b.nz + l);
      const V8 tx = _mm512_load_pd(b.tangentialX + l), ty = _mm512_load_pd(b.tangentialY + l),
               tz = _mm512_load_pd(b.tangentialZ + l);
      column[4] = ny * tz - nz * ty;
      column[5] = nz * tx - nx * tz;
      column[6] = nx * ty - ny * tx;
    }
    transpose8(column);
    storeRecords(push, at.record + l, lanes, column);
    if (pushSecond != nullptr) storeRecords(pushSecond, at.second + l, lanes, column);
  }
#else
  for (int l = 0; l < count; ++l) {
    double* h = history + kHistoryDoubles * at.record[l];
    for (int f = 0; f < kHistoryDoubles; ++f) h[f] = historyField(b, f)[l];
    double* q = push + kPushDoubles * at.record[l];
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
    const double tx = b.tangentialX[l], ty = b.tangentialY[l], tz = b.tangentialZ[l];
    q[0] = b.forceX[l];
    q[1] = b.forceY[l];
    q[2] = b.forceZ[l];
    q[3] = q[7] = 0.0;
    q[4] = Model::kRotation ? ny * tz - nz * ty : 0.0;
    q[5] = Model::kRotation ? nz * tx - nx * tz : 0.0;
    q[6] = Model::kRotation ? nx * ty - ny * tx : 0.0;
    if (pushSecond != nullptr) {
      for (int f = 0; f < kPushDoubles; ++f) pushSecond[kPushDoubles * at.second[l] + f] = q[f];
    }
  }
#endif
}

// The lanes' coefficients, lane by lane, from the table (scenes of several species; with
// one the caller fills them once).
inline void loadCoefficients(const CoefficientTable& table, const int* row, int count,
                             ContactLanes& b) {
  for (int l = 0; l < count; ++l) {
    const double* t = table.values + kCoefficientDoubles * row[l];
    b.kn[l] = t[0];
    b.dampN[l] = t[1];
    b.kt[l] = t[2];
    b.dampT[l] = t[3];
    b.mu[l] = t[4];
    b.slipDashpot[l] = t[5];
  }
}

template <class Model>
void gatherPairGeometry(const ParticleColumns& p, const BatchIndex& at, int count,
                        ContactLanes& b) {
  constexpr bool kSpins = Model::kRotation;
#if defined(__AVX512F__)
  for (int l = 0; l < count; l += kVector) {
    Lanes8 xi[3], xj[3], vi[3], vj[3], wi[3], wj[3];
    loadTriples(p.position, at.i + l, xi[0].v, xi[1].v, xi[2].v);
    loadTriples(p.position, at.j + l, xj[0].v, xj[1].v, xj[2].v);
    loadTriples(p.velocity, at.i + l, vi[0].v, vi[1].v, vi[2].v);
    loadTriples(p.velocity, at.j + l, vj[0].v, vj[1].v, vj[2].v);
    if constexpr (kSpins) {
      loadTriples(p.spin, at.i + l, wi[0].v, wi[1].v, wi[2].v);
      loadTriples(p.spin, at.j + l, wj[0].v, wj[1].v, wj[2].v);
    }
    const LaneGeometry<Lanes8> g =
        pairGeometry<kSpins>(xi, xj, Lanes8{loadScattered(p.radius, at.i + l)},
                             Lanes8{loadScattered(p.radius, at.j + l)}, vi, vj, wi, wj);
    _mm512_store_pd(b.nx + l, g.n[0].v);
    _mm512_store_pd(b.ny + l, g.n[1].v);
    _mm512_store_pd(b.nz + l, g.n[2].v);
    _mm512_store_pd(b.delta + l, g.delta.v);
    _mm512_store_pd(b.vx + l, g.v[0].v);
    _mm512_store_pd(b.vy + l, g.v[1].v);
    _mm512_store_pd(b.vz + l, g.v[2].v);
  }
#else
  for (int l = 0; l < count; ++l) {
    const int i = 3 * at.i[l], j = 3 * at.j[l];
    const double* x = p.position;
    const double* v = p.velocity;
    const double* w = p.spin;
    const double xi[3] = {x[i], x[i + 1], x[i + 2]}, xj[3] = {x[j], x[j + 1], x[j + 2]};
    const double vi[3] = {v[i], v[i + 1], v[i + 2]}, vj[3] = {v[j], v[j + 1], v[j + 2]};
    const double wi[3] = {kSpins ? w[i] : 0.0, kSpins ? w[i + 1] : 0.0, kSpins ? w[i + 2] : 0.0};
    const double wj[3] = {kSpins ? w[j] : 0.0, kSpins ? w[j + 1] : 0.0, kSpins ? w[j + 2] : 0.0};
    const LaneGeometry<double> g = pairGeometry<kSpins>(xi, xj, p.radius[at.i[l]],
                                                       p.radius[at.j[l]], vi, vj, wi, wj);
    b.nx[l] = g.n[0];
    b.ny[l] = g.n[1];
    b.nz[l] = g.n[2];
    b.delta[l] = g.delta;
    b.vx[l] = g.v[0];
    b.vy[l] = g.v[1];
    b.vz[l] = g.v[2];
  }
#endif
}

template <class Model, class Real>
void evaluatePairBatch(const ParticleColumns& p, const CoefficientTable& table,
                       const PairColumns& c, const BatchIndex& at, int count, ContactLanes& b,
                       double dt, double slipVelocity) {
  gatherPairGeometry<Model>(p, at, count, b);
  loadHistories<Model>(c.history, at, count, b);
  if (table.speciesCount > 1) {
    int row[ContactLanes::kWidth];
    for (int l = 0; l < count; ++l) {
      row[l] = p.species[at.i[l]] * table.speciesCount + p.species[at.j[l]];
    }
    loadCoefficients(table, row, count, b);
  }
  evaluateLanes<Model, Real>(b, count, dt, slipVelocity);
  storeContacts<Model>(b, at, count, c.history, c.push, c.pushIncoming);
}

template <class Model, class Real>
void evaluateWallBatch(const ParticleColumns& p, const CoefficientTable& table,
                       const WallColumns& walls, const BatchIndex& at, int count,
                       ContactLanes& b, double dt, double slipVelocity) {
  // In locals: the vectorizer gives up on loads from the struct's arrays inside the loop.
  const double ox = walls.offset[0], oy = walls.offset[1], oz = walls.offset[2];
  const double ex = walls.extent[0], ey = walls.extent[1], ez = walls.extent[2];
  const double ux = walls.velocity[0], uy = walls.velocity[1], uz = walls.velocity[2];
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const int i = at.i[l], wall = at.j[l];
    const int axis = wall / 2;
    const bool high = wall % 2 == 1;
    const int i3 = 3 * i;
    const double r = p.radius[i];
    // Along the wall's axis, chosen from all three (a gather at i3 + axis would not vectorize).
    const auto along = [axis](double x, double y, double z) {
      return axis == 0 ? x : (axis == 1 ? y : z);
    };
    const double* x = p.position;
    const double inCavity = along(x[i3] - ox, x[i3 + 1] - oy, x[i3 + 2] - oz);
    const double gap = high ? along(ex, ey, ez) - inCavity : inCavity;
    const double sign = high ? 1.0 : -1.0;
    const double nx = axis == 0 ? sign : 0.0, ny = axis == 1 ? sign : 0.0,
                 nz = axis == 2 ? sign : 0.0;
    const double* v = p.velocity;
    double vx = v[i3] - ux, vy = v[i3 + 1] - uy, vz = v[i3 + 2] - uz;
    if constexpr (Model::kRotation) {
      const double* w = p.spin;
      const double ax = r * nx, ay = r * ny, az = r * nz;
      vx += w[i3 + 1] * az - w[i3 + 2] * ay;
      vy += w[i3 + 2] * ax - w[i3] * az;
      vz += w[i3] * ay - w[i3 + 1] * ax;
    }
    b.nx[l] = nx;
    b.ny[l] = ny;
    b.nz[l] = nz;
    b.delta[l] = r - gap;  // <= 0: the contact has just ended
    b.vx[l] = vx;
    b.vy[l] = vy;
    b.vz[l] = vz;
  }
  loadHistories<Model>(walls.history, at, count, b);
  if (table.speciesCount > 1) {
    int row[ContactLanes::kWidth];
    for (int l = 0; l < count; ++l) row[l] = p.species[at.i[l]];
    loadCoefficients(table, row, count, b);
  }
  evaluateLanes<Model, Real>(b, count, dt, slipVelocity);
  storeContacts<Model>(b, at, count, walls.history, walls.push, nullptr);
}

}  // namespace granudamp::GRANUDAMP_LANE_ISA

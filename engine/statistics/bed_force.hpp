#pragma once
// A damper characterized on a prescribed cavity X = a sin(wt): the bed's force on the cavity
// F(t) resolved on the fundamental over each block of whole periods,
//   F ~ F_s sin(wt) + F_c cos(wt) = -m_eff X'' - c_eff X'   (X'' = -a w^2 sin, X' = a w cos),
// so m_eff = F_s / (a w^2), c_eff = -F_c / (a w): the bed acts on the fundamental like a mass
// m_eff and a dashpot c_eff (Yang; Meyer & Seifried 2021). The cavity's velocity is the pure
// fundamental, so the power into the bed is 1/2 c_eff (a w)^2 whatever the harmonics carry.
#include <span>
#include <vector>

#include "interval.hpp"
#include "output_analysis.hpp"

namespace granudamp {

// Sums over a block's steps (firstStep, lastStep] of the bed's force F (N) at each step's end,
// and the ledger there: what a block of a prescribed harmonic drive records.
struct BedForceSums {
  double sinSum = 0.0, cosSum = 0.0;   // N: sum of F sin(wt), F cos(wt)
  double sum = 0.0, squares = 0.0;     // N, N^2
  double wallWorkAfter = 0.0;          // J, the ledger's wall work after the last step
  double dissipatedBefore = 0.0;       // J, normal damping and friction before the first step
  double dissipatedAfter = 0.0;        // J, and after the last
};

// One block's fundamental and what follows from it (a block of n steps of dt).
struct BedForceBlock {
  double effectiveMass = 0.0;     // kg
  double effectiveDamping = 0.0;  // N s/m
  double power = 0.0;             // W, the walls' work on the bed over the block's time
  double dissipatedPower = 0.0;   // W, the ledger's normal damping and friction over it
  double harmonicShare = 0.0;     // r.m.s. of F less its mean and fundamental / r.m.s. of F less its mean
};
// wallWorkBefore: the ledger's wall work before the block's first step.
BedForceBlock resolveBlock(const BedForceSums& sums, double wallWorkBefore, long steps, double dt,
                           double amplitude, double frequency);

struct BedForceEstimate {
  Interval effectiveMass;     // kg
  Interval effectiveDamping;  // N s/m
  Interval power;             // W, the walls' work on the bed over the kept blocks' time
  Interval harmonicShare;
  double dissipatedPower = 0.0;  // W, the ledger's over the kept blocks (the same window)
  double forceAmplitude = 0.0;   // N, |F_s + i F_c| of the means
  // c_eff w / (m_eff w^2) = c_eff / (m_eff w): the dashpot's force over the mass's on the
  // fundamental (0 for a bed moving with the cavity); NaN where m_eff is 0.
  double lossFactor = 0.0;
  int blocksDeleted = 0, blocksUsed = 0;
  bool warmupEnded = false, independentBatches = false, stationary = false;
  bool band = false;  // the intervals are the kept blocks' bands (every block within precision)
};

// The warm-up cut is the larger of MSER's on m_eff's and on c_eff's block series; the
// intervals are batch means over the blocks after it (each series its own batches).
BedForceEstimate estimateBedForce(std::span<const BedForceBlock> blocks, double amplitude,
                                  double frequency, double confidence);

// A characterization point may stop when both components of the fundamental are known to
// `precision` of its amplitude: the half-widths of m_eff a w^2 and of c_eff a w at most
// precision x |F1|, with the warm-up over, independent batches and no drift left, on at
// least minBlocks kept blocks. Failing that, when every kept block's m_eff a w^2 and
// c_eff a w lie within precision x |F1| of their means: the estimate's intervals become
// those bands (a bed moving with the cavity repeats itself period after period, which batch
// means' correlation test cannot tell from a slow drift).
bool bedForcePrecise(BedForceEstimate& estimate, std::span<const BedForceBlock> blocks,
                     double amplitude, double frequency, double precision, int minBlocks);

}  // namespace granudamp

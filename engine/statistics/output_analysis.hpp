#pragma once
// Output analysis of a steady-state run (the textbook recipe for a simulated stationary
// process): delete the warm-up by MSER, then a confidence interval for the mean by batch
// means, batches grown until their lag-1 autocorrelation is not significant. The series
// are per-block values (each already the mean of x^2 over whole excitation periods).
#include <span>
#include <vector>

#include "distributions.hpp"
#include "interval.hpp"

namespace granudamp {

// MSER-m: the number of leading observations to delete, a whole number of batches of m,
// minimizing sum (Z_i - mean)^2 / (k - d)^2 over the k batch means Z_i kept (White 1997),
// d in [0, k/2]. Batches of 5 (MSER-5) smooth a period-to-period swing that would hide a
// slow decay from MSER on single blocks. A minimum at the cap d = k/2 means the transient
// may not be over: see `warmupEnded`.
inline constexpr int kMserBatch = 5;
struct Truncation {
  int deleted = 0;
  bool warmupEnded = false;  // the minimum lies in the first half of the series
};
Truncation mserTruncation(std::span<const double> series, int batch = kMserBatch);

struct MeanInterval {
  Interval mean;       // the mean and its confidence interval (dof: batches - 1)
  int used = 0;        // observations in the estimate (after the warm-up)
  int batchSize = 0;   // observations per batch
  int batches = 0;
  bool independentBatches = false;  // lag-1 autocorrelation of the batch means not significant
  // The means of the first and second halves differ by at most twice the half-width (the
  // standard error of their difference is twice that of the whole): no drift is left.
  bool stationary = true;
  double drift = 0.0;  // second half's mean less the first's
  double halfWidth() const { return mean.halfWidth(); }
  // Fewer than two batches have no spread to estimate: [low, high] is the value itself, which
  // is no interval, and reports must say there is none rather than print it as exact.
  bool hasInterval() const { return mean.exists(); }
};

// Batch means over `series` (warm-up already deleted): batch sizes 1, 2, 4, ... while at
// least `minBatches` batches remain; the first whose lag-1 autocorrelation r1 is at most
// z_{0.95} / sqrt(k) (one-sided: positive correlation is what narrows an interval falsely)
// is used; when none passes, the largest is, with independentBatches false. The interval is
// mean +- t_{k-1} s / sqrt(k) at `confidence`, s^2 inflated by (1 + r) / (1 - r) for the
// correlation r left between the batches. Fewer than 2 observations: no interval
// (hasInterval() false; low = high = the value), not independent.
MeanInterval batchMeansInterval(std::span<const double> series, double confidence,
                                int minBatches = 10);

// The mean of a quantity sampled `perPeriod` times a period of a periodic drive (a count that
// swings with the phase, so only whole periods are independent samples of it): the whole
// periods' means (a last, partial period left out) as the series of batchMeansInterval, with
// batches of as few as 2. `used` is the number of whole periods; fewer than 2: no interval.
MeanInterval wholePeriodMean(std::span<const double> samples, std::size_t perPeriod,
                             double confidence);

// Warm-up deletion and the interval together: what a point's estimate is.
struct SeriesEstimate {
  Truncation warmup;
  MeanInterval interval;
};
SeriesEstimate estimateMean(std::span<const double> series, double confidence,
                            int minBatches = 10);

// The r.m.s. of x from per-block mean squares of x (blocks of equal length): the interval
// of the mean square, its square root (a monotone map keeps the confidence). With
// `deleteWarmup` the leading blocks MSER names are dropped first.
struct RmsEstimate {
  Interval rms;  // m; dof: the batches' less one (the band's too, see bandEstimate)
  int blocksUsed = 0, blocksDeleted = 0, batchSize = 0, batches = 0;
  bool independentBatches = false, warmupEnded = true, stationary = true;
  double relativeDrift = 0.0;  // of the mean square, halves' difference over the mean
  bool band = false;  // [low, high] is the kept blocks' band (bandEstimate), not batch means
  bool hasInterval() const { return rms.exists(); }  // as MeanInterval's
};
RmsEstimate estimateRms(std::span<const double> blockMeanSquares, double confidence,
                        bool deleteWarmup, int minBatches = 10);

// The same estimate with its interval the band of the kept blocks: from the smallest block
// r.m.s. to the largest (the blocks after e.blocksDeleted). Not a confidence interval: a
// bound on where the series has been, which holds its mean wherever the series stays. A
// nearly periodic response (the bed moving with the cavity, a beat dying out) has blocks
// within a fraction of a per cent whose batches the lag-1 test finds correlated and whose
// warm-up MSER cannot place; its band shows it precise long before batch means can. The band
// keeps the batches' dof: pooled with other starts (poolStarts) its half-width is read as a
// t interval's, which, the band being wider than the mean's interval, errs wide.
RmsEstimate bandEstimate(std::span<const double> blockMeanSquares, const RmsEstimate& e);

}  // namespace granudamp

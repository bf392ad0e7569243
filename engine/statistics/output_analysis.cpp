#include "output_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "distributions.hpp"

namespace granudamp {

namespace {

double sampleVariance(std::span<const double> x, double mean) {
  double sum = 0.0;
  for (const double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size() - 1);
}

double average(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

}  // namespace

Truncation mserTruncation(std::span<const double> series, int batch) {
  // MSER over the means of `batch` consecutive observations (a remainder at the end is
  // left out of the statistic): cuts fall on whole batches.
  const std::size_t m = static_cast<std::size_t>(std::max(1, batch));
  const std::size_t n = series.size() / m;
  if (n < 2) return {0, true};
  std::vector<double> means(n);
  for (std::size_t i = 0; i < n; ++i) means[i] = average(series.subspan(i * m, m));
  // Suffix sums give every d's statistic in one pass.
  std::vector<double> sum(n + 1, 0.0), squares(n + 1, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    sum[i] = sum[i + 1] + means[i];
    squares[i] = squares[i + 1] + means[i] * means[i];
  }
  std::size_t best = 0;
  double bestValue = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d <= n / 2; ++d) {
    const double kept = static_cast<double>(n - d);
    const double value = std::max(0.0, squares[d] - sum[d] * sum[d] / kept) / (kept * kept);
    if (value < bestValue) {
      bestValue = value;
      best = d;
    }
  }
  return {static_cast<int>(best * m), best < n / 2};
}

MeanInterval batchMeansInterval(std::span<const double> series, double confidence,
                                int minBatches) {
  MeanInterval out;
  out.mean.confidence = confidence;
  out.used = static_cast<int>(series.size());
  if (series.empty()) return out;
  out.mean.value = average(series);
  out.mean.low = out.mean.high = out.mean.value;
  if (series.size() < 2) return out;
  const int n = static_cast<int>(series.size());
  const int fewest = std::max(2, std::min(minBatches, n));
  // The batch size: the first whose batch means pass the lag-1 test, or the largest tried.
  std::vector<double> means;
  double grand = 0.0, r1 = 0.0;
  for (int size = 1; n / size >= fewest; size *= 2) {
    const int k = n / size;
    // The newest k batches: a remainder is dropped from the start, nearest the warm-up.
    const std::span<const double> tail = series.last(static_cast<std::size_t>(k * size));
    means.assign(static_cast<std::size_t>(k), 0.0);
    for (int b = 0; b < k; ++b) {
      means[b] = average(tail.subspan(static_cast<std::size_t>(b * size), size));
    }
    grand = average(means);
    double lagged = 0.0, spread = 0.0;
    for (int b = 0; b < k; ++b) {
      spread += (means[b] - grand) * (means[b] - grand);
      if (b > 0) lagged += (means[b] - grand) * (means[b - 1] - grand);
    }
    r1 = spread > 0.0 ? lagged / spread : 0.0;
    out.batchSize = size;
    out.batches = k;
    out.independentBatches = r1 <= normalQuantile(0.95) / std::sqrt(static_cast<double>(k));
    if (out.independentBatches) break;
  }
  const int k = out.batches;
  // What correlation is left between batches (r1 less its small-sample bias, Marriott
  // and Pope) inflates the variance of their mean as for AR(1): without it 1,000 AR(1)
  // series of 400 at phi = 0.8 are covered 90% of the time, with it 94%.
  const double residual = std::clamp(r1 + (1.0 + 4.0 * r1) / k, 0.0, 0.9);
  const double standardError =
      std::sqrt(sampleVariance(means, grand) / k * (1.0 + residual) / (1.0 - residual));
  out.mean.dof = k - 1;
  const double halfWidth = twoSidedQuantile(confidence, out.mean.dof) * standardError;
  out.mean.low = out.mean.value - halfWidth;
  out.mean.high = out.mean.value + halfWidth;
  const std::size_t half = series.size() / 2;
  out.drift = average(series.last(half)) - average(series.first(half));
  out.stationary = std::abs(out.drift) <= 2.0 * out.halfWidth();
  return out;
}

MeanInterval wholePeriodMean(std::span<const double> samples, std::size_t perPeriod,
                             double confidence) {
  std::vector<double> means;
  for (std::size_t begin = 0; perPeriod > 0 && begin + perPeriod <= samples.size();
       begin += perPeriod) {
    means.push_back(average(samples.subspan(begin, perPeriod)));
  }
  return batchMeansInterval(means, confidence, 2);
}

SeriesEstimate estimateMean(std::span<const double> series, double confidence,
                            int minBatches) {
  SeriesEstimate e;
  e.warmup = mserTruncation(series, kMserBatch);
  e.interval =
      batchMeansInterval(series.subspan(static_cast<std::size_t>(e.warmup.deleted)),
                         confidence, minBatches);
  return e;
}

RmsEstimate estimateRms(std::span<const double> blockMeanSquares, double confidence,
                        bool deleteWarmup, int minBatches) {
  SeriesEstimate e;
  if (deleteWarmup) {
    e = estimateMean(blockMeanSquares, confidence, minBatches);
  } else {
    e.interval = batchMeansInterval(blockMeanSquares, confidence, minBatches);
  }
  RmsEstimate r;
  const Interval& meanSquare = e.interval.mean;
  r.rms = Interval{std::sqrt(std::max(0.0, meanSquare.value)),
                   std::sqrt(std::max(0.0, meanSquare.low)),
                   std::sqrt(std::max(0.0, meanSquare.high)), confidence, meanSquare.dof};
  r.blocksUsed = e.interval.used;
  r.blocksDeleted = e.warmup.deleted;
  r.batchSize = e.interval.batchSize;
  r.batches = e.interval.batches;
  r.independentBatches = e.interval.independentBatches;
  r.warmupEnded = e.warmup.warmupEnded;
  r.stationary = e.interval.stationary;
  r.relativeDrift = meanSquare.value > 0.0 ? e.interval.drift / meanSquare.value : 0.0;
  return r;
}

RmsEstimate bandEstimate(std::span<const double> blockMeanSquares, const RmsEstimate& e) {
  RmsEstimate band = e;
  const auto kept = blockMeanSquares.subspan(static_cast<std::size_t>(e.blocksDeleted));
  if (kept.empty()) return band;
  const auto [lowest, highest] = std::minmax_element(kept.begin(), kept.end());
  band.rms.low = std::sqrt(std::max(0.0, *lowest));
  band.rms.high = std::sqrt(std::max(0.0, *highest));
  band.band = true;
  return band;
}

}  // namespace granudamp

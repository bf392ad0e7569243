#include "output_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace granudamp {

namespace {

// The regularized incomplete beta I_x(a, b) by its continued fraction (modified Lentz).
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incompleteBeta(b, a, 1.0 - x);
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
               b * std::log1p(-x)) / a;
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
  double f = d;
  for (int m = 1; m <= 300; ++m) {
    for (const bool even : {true, false}) {
      const double numerator =
          even ? m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m))
               : -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
      d = 1.0 + numerator * d;
      d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1.0 + numerator / c;
      if (std::abs(c) < kTiny) c = kTiny;
      f *= c * d;
      if (!even && std::abs(c * d - 1.0) < 1e-15) return front * f;
    }
  }
  return front * f;
}

double studentTCdf(double t, int dof) {
  const double nu = dof;
  const double tail = 0.5 * incompleteBeta(0.5 * nu, 0.5, nu / (nu + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

// The x in [lo, hi] where the increasing cdf reaches p, by bisection (robust in both tails).
template <class Cdf>
double invert(const Cdf& cdf, double p, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double sampleVariance(std::span<const double> x, double mean) {
  double sum = 0.0;
  for (const double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size() - 1);
}

double average(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

}  // namespace

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normalPdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }

double normalQuantile(double p) { return invert(normalCdf, p, -40.0, 40.0); }

double studentTQuantile(double p, int dof) {
  return invert([dof](double t) { return studentTCdf(t, dof); }, p, -1e7, 1e7);
}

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
  out.used = static_cast<int>(series.size());
  if (series.empty()) return out;
  out.mean = average(series);
  out.low = out.high = out.mean;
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
  const double halfWidth = studentTQuantile(0.5 * (1.0 + confidence), k - 1) * standardError;
  out.low = out.mean - halfWidth;
  out.high = out.mean + halfWidth;
  const std::size_t half = series.size() / 2;
  out.drift = average(series.last(half)) - average(series.first(half));
  out.stationary = std::abs(out.drift) <= 2.0 * out.halfWidth();
  return out;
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
  r.rms = std::sqrt(std::max(0.0, e.interval.mean));
  r.low = std::sqrt(std::max(0.0, e.interval.low));
  r.high = std::sqrt(std::max(0.0, e.interval.high));
  r.relativeHalfWidth = r.rms > 0.0 ? 0.5 * (r.high - r.low) / r.rms : 0.0;
  r.blocksUsed = e.interval.used;
  r.blocksDeleted = e.warmup.deleted;
  r.batchSize = e.interval.batchSize;
  r.batches = e.interval.batches;
  r.independentBatches = e.interval.independentBatches;
  r.warmupEnded = e.warmup.warmupEnded;
  r.stationary = e.interval.stationary;
  r.relativeDrift = e.interval.mean > 0.0 ? e.interval.drift / e.interval.mean : 0.0;
  return r;
}

RmsEstimate bandEstimate(std::span<const double> blockMeanSquares, const RmsEstimate& e) {
  RmsEstimate band = e;
  const auto kept = blockMeanSquares.subspan(static_cast<std::size_t>(e.blocksDeleted));
  if (kept.empty()) return band;
  const auto [lowest, highest] = std::minmax_element(kept.begin(), kept.end());
  band.low = std::sqrt(std::max(0.0, *lowest));
  band.high = std::sqrt(std::max(0.0, *highest));
  band.relativeHalfWidth = band.rms > 0.0 ? 0.5 * (band.high - band.low) / band.rms : 0.0;
  band.band = true;
  return band;
}

PooledInterval poolStarts(std::span<const MeanInterval> starts, double confidence) {
  PooledInterval out;
  if (starts.empty()) return out;
  const double s = static_cast<double>(starts.size());
  double variance = 0.0, dofDenominator = 0.0, highestLow = -INFINITY, lowestHigh = INFINITY;
  double lowest = INFINITY, highest = -INFINITY;
  for (const MeanInterval& m : starts) {
    out.mean += m.mean / s;
    if (m.batches >= 2) {
      const double se =
          m.halfWidth() / studentTQuantile(0.5 * (1.0 + confidence), m.batches - 1) / s;
      variance += se * se;
      dofDenominator += se * se * se * se / (m.batches - 1);
    }
    highestLow = std::max(highestLow, m.low);
    lowestHigh = std::min(lowestHigh, m.high);
    lowest = std::min(lowest, m.low);
    highest = std::max(highest, m.high);
  }
  out.disagree = starts.size() > 1 && highestLow > lowestHigh;
  if (out.disagree) {
    out.low = lowest;
    out.high = highest;
    return out;
  }
  // Welch-Satterthwaite degrees of freedom, rounded down (conservative); the 1e-9 keeps a
  // whole number that rounding left a hair below it (one start of k batches: k - 1).
  const int dof = dofDenominator > 0.0
                      ? std::max(1, static_cast<int>(std::floor(
                                        variance * variance / dofDenominator + 1e-9)))
                      : 1;
  const double half = studentTQuantile(0.5 * (1.0 + confidence), dof) * std::sqrt(variance);
  out.low = out.mean - half;
  out.high = out.mean + half;
  for (const MeanInterval& m : starts) {
    out.low = std::min(out.low, m.mean);
    out.high = std::max(out.high, m.mean);
  }
  return out;
}

PooledInterval poolRmsStarts(std::span<const MeanInterval> startsRms, double confidence) {
  std::vector<MeanInterval> meanSquares(startsRms.begin(), startsRms.end());
  for (MeanInterval& m : meanSquares) {
    const double square = m.mean * m.mean, high = m.high * m.high;
    m.low = m.low > 0.0 ? m.low * m.low : 2.0 * square - high;
    m.mean = square;
    m.high = high;
  }
  PooledInterval pooled = poolStarts(meanSquares, confidence);
  pooled.mean = std::sqrt(std::max(0.0, pooled.mean));
  pooled.low = std::sqrt(std::max(0.0, pooled.low));
  pooled.high = std::sqrt(std::max(0.0, pooled.high));
  return pooled;
}

}  // namespace granudamp

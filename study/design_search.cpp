#include "design_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "output_analysis.hpp"

namespace granudamp {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The prior variance of the objective's mean level (standardized): a constant term of the
// kernel, so that the data's mean is itself uncertain (with few or noisy evaluations the
// band does not collapse onto it).
constexpr double kMeanVariance = 1.0;

// The k-th point (k >= 1) of the Halton sequence in the given prime base, in [0, 1).
double halton(long k, int base) {
  double value = 0.0, fraction = 1.0;
  while (k > 0) {
    fraction /= base;
    value += fraction * static_cast<double>(k % base);
    k /= base;
  }
  return value;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};

std::size_t levelCombinations(const std::vector<DesignAxis>& axes) {
  std::size_t count = 1;
  for (const DesignAxis& a : axes) count *= a.discrete() ? a.levels.size() : 1;
  return count;
}

// The design of continuous Halton point k (k >= 1) and discrete combination c.
std::vector<double> design(const std::vector<DesignAxis>& axes, long k, std::size_t c) {
  std::vector<double> x(axes.size());
  int continuous = 0;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const DesignAxis& axis = axes[a];
    if (axis.discrete()) {
      x[a] = axis.levels[c % axis.levels.size()];
      c /= axis.levels.size();
    } else {
      x[a] = axis.low + (axis.high - axis.low) * halton(k, kPrimes[continuous++ % 12]);
    }
  }
  return x;
}

}  // namespace

Surrogate::Surrogate(std::vector<DesignAxis> axes, std::vector<Observation> data)
    : axes_(std::move(axes)), data_(std::move(data)), lengthScales_(axes_.size(), 0.3) {
  if (data_.empty()) throw std::invalid_argument("a surrogate needs at least one evaluation");
  double sum = 0.0;
  for (const Observation& o : data_) sum += o.value;
  offset_ = sum / static_cast<double>(data_.size());
  double square = 0.0;
  for (const Observation& o : data_) square += (o.value - offset_) * (o.value - offset_);
  const double spread = std::sqrt(square / static_cast<double>(data_.size()));
  double noise = 0.0;
  for (const Observation& o : data_) noise += o.sigma / static_cast<double>(data_.size());
  // The prior's scale: the data's spread, or their noise where that is larger (values within
  // their noise of each other say little about how far the objective may range).
  scale_ = std::max(spread, noise);
  if (!(scale_ > 0.0)) scale_ = 1.0;
  for (const Observation& o : data_) inputs_.push_back(unitCoordinates(axes_, o.x));
  // Coordinate search for the hyperparameters: each length scale, then the signal
  // variance, over a grid, twice round; ties keep the earlier (shorter) value.
  const double grid[] = {0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.5};
  const double variances[] = {0.25, 0.5, 1.0, 2.0, 4.0};
  double best = fit();
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      double chosen = lengthScales_[a];
      for (const double l : grid) {
        lengthScales_[a] = l;
        const double value = fit();
        if (value > best) {
          best = value;
          chosen = l;
        }
      }
      lengthScales_[a] = chosen;
    }
    double chosen = signalVariance_;
    for (const double v : variances) {
      signalVariance_ = v;
      const double value = fit();
      if (value > best) {
        best = value;
        chosen = v;
      }
    }
    signalVariance_ = chosen;
  }
  logLikelihood_ = fit();
}

std::vector<double> unitCoordinates(const std::vector<DesignAxis>& axes,
                                    const std::vector<double>& x) {
  std::vector<double> u(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const DesignAxis& axis = axes[a];
    if (axis.categorical) {
      u[a] = x[a];  // compared for equality only
      continue;
    }
    double low = axis.low, high = axis.high;
    if (axis.discrete()) {
      low = *std::min_element(axis.levels.begin(), axis.levels.end());
      high = *std::max_element(axis.levels.begin(), axis.levels.end());
    }
    u[a] = high > low ? (x[a] - low) / (high - low) : 0.0;
  }
  return u;
}

std::size_t nearestObservation(const std::vector<DesignAxis>& axes,
                               const std::vector<Observation>& evaluations,
                               const std::vector<double>& x) {
  const std::vector<double> u = unitCoordinates(axes, x);
  std::size_t nearest = 0;
  double nearestDistance = INFINITY;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const std::vector<double> v = unitCoordinates(axes, evaluations[i].x);
    double d2 = 0.0;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const double d = axes[a].categorical ? (u[a] == v[a] ? 0.0 : 1.0) : u[a] - v[a];
      d2 += d * d;
    }
    if (d2 < nearestDistance) {
      nearestDistance = d2;
      nearest = i;
    }
  }
  return nearest;
}

double Surrogate::kernel(const std::vector<double>& a, const std::vector<double>& b) const {
  double r2 = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = axes_[k].categorical ? (a[k] == b[k] ? 0.0 : 1.0) : a[k] - b[k];
    r2 += d * d / (lengthScales_[k] * lengthScales_[k]);
  }
  return signalVariance_ * std::exp(-0.5 * r2) + kMeanVariance;
}

double Surrogate::fit() {
  const auto n = static_cast<Eigen::Index>(data_.size());
  Eigen::MatrixXd k(n, n);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    y[i] = (data_[i].value - offset_) / scale_;
    for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = kernel(inputs_[i], inputs_[j]);
    const double noise = data_[i].sigma / scale_;
    // A small jitter keeps two evaluations of one design factorizable.
    k(i, i) += noise * noise + 1e-8 * signalVariance_;
  }
  covariance_.compute(k);
  if (covariance_.info() != Eigen::Success) return -kInfinity;
  weights_ = covariance_.solve(y);
  const Eigen::MatrixXd l = covariance_.matrixL();
  return -0.5 * y.dot(weights_) - l.diagonal().array().log().sum() -
         0.5 * static_cast<double>(n) * std::log(2.0 * M_PI);
}

Prediction Surrogate::predict(const std::vector<double>& x) const {
  const std::vector<double> u = unitCoordinates(axes_, x);
  const auto n = static_cast<Eigen::Index>(data_.size());
  Eigen::VectorXd cross(n);
  for (Eigen::Index i = 0; i < n; ++i) cross[i] = kernel(u, inputs_[i]);
  const double mean = cross.dot(weights_);
  const Eigen::VectorXd v = covariance_.matrixL().solve(cross);
  const double variance = std::max(0.0, signalVariance_ + kMeanVariance - v.squaredNorm());
  return Prediction{offset_ + scale_ * mean, scale_ * std::sqrt(variance)};
}

double expectedImprovement(const Prediction& p, double best) {
  const double gain = best - p.mean;
  if (!(p.sd > 0.0)) return std::max(gain, 0.0);
  const double z = gain / p.sd;
  return gain * normalCdf(z) + p.sd * normalPdf(z);
}

std::vector<double> spaceFillingDesign(const std::vector<DesignAxis>& axes, int index) {
  return design(axes, index + 1, static_cast<std::size_t>(index) % levelCombinations(axes));
}

namespace {

BestDesign bestOf(const Surrogate& surrogate, const std::vector<Observation>& evaluations) {
  BestDesign best;
  best.prediction.mean = kInfinity;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Prediction p = surrogate.predict(evaluations[i].x);
    if (p.mean < best.prediction.mean) best = BestDesign{i, p};
  }
  return best;
}

}  // namespace

BestDesign bestDesign(const std::vector<DesignAxis>& axes,
                      const std::vector<Observation>& evaluations) {
  return bestOf(Surrogate(axes, evaluations), evaluations);
}

SearchStep proposeDesign(const std::vector<DesignAxis>& axes,
                         const std::vector<Observation>& evaluations,
                         const SearchSettings& settings,
                         const std::function<bool(const std::vector<double>&)>& feasible) {
  const auto allowed = [&](const std::vector<double>& x) { return !feasible || feasible(x); };
  const int done = static_cast<int>(evaluations.size());
  if (done >= settings.budget) return {};
  if (done < settings.initialDesigns) {
    // Space-filling designs, skipping those that cannot be evaluated.
    for (int k = done; k < done + settings.candidates; ++k) {
      std::vector<double> x = spaceFillingDesign(axes, k);
      const bool seen = std::any_of(evaluations.begin(), evaluations.end(),
                                    [&](const Observation& o) { return o.x == x; });
      if (!seen && allowed(x)) return SearchStep{std::move(x), kInfinity};
    }
    return {};
  }
  const Surrogate surrogate(axes, evaluations);
  const BestDesign best = bestOf(surrogate, evaluations);
  const std::size_t combinations = levelCombinations(axes);
  std::vector<SearchStep> candidates;
  // Halton points after the space-filling ones, so that no candidate repeats one exactly.
  for (int k = 0; k < settings.candidates; ++k) {
    for (std::size_t c = 0; c < combinations; ++c) {
      std::vector<double> x = design(axes, settings.initialDesigns + 1 + k, c);
      const double ei = expectedImprovement(surrogate.predict(x), best.prediction.mean);
      candidates.push_back(SearchStep{std::move(x), ei});
    }
  }
  // Largest first; equal ones in candidate order.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SearchStep& a, const SearchStep& b) {
                     return a.expectedImprovement > b.expectedImprovement;
                   });
  const double stop = settings.stopFraction * evaluations[best.index].sigma;
  for (SearchStep& c : candidates) {
    if (c.expectedImprovement < stop) break;
    if (allowed(c.x)) return std::move(c);
  }
  return {};
}

SearchResult minimize(const std::vector<DesignAxis>& axes,
                      const std::function<Observation(const std::vector<double>&)>& evaluate,
                      const SearchSettings& settings) {
  SearchResult result;
  for (;;) {
    const SearchStep step = proposeDesign(axes, result.evaluations, settings);
    if (step.x.empty()) {
      result.converged = static_cast<int>(result.evaluations.size()) < settings.budget;
      break;
    }
    result.evaluations.push_back(evaluate(step.x));
  }
  if (!result.evaluations.empty()) result.best = bestDesign(axes, result.evaluations);
  return result;
}

}  // namespace granudamp

#pragma once
// The search behind `granudamp design` (issue 17): Bayesian optimization of an objective that
// is costly (a peak search of simulations) and noisy (every value comes with an interval).
// A Gaussian-process surrogate takes each evaluation's own noise; the next design is the one
// of largest expected improvement; the search stops when no candidate is expected to improve
// on the best by more than the objective's own uncertainty, or when the budget is spent.
// Deterministic: no random numbers (candidates from a Halton sequence), so a rerun with the
// same evaluations proposes the same designs.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "design_loader.hpp"

namespace granudamp {

// One evaluated design: its variables (one value an axis, in the axis's units), the
// objective (smaller is better) and the objective's standard error (> 0).
struct Observation {
  std::vector<double> x;
  double value = 0.0;
  double sigma = 0.0;
};

// x on [0, 1] an axis (a discrete one between its smallest and largest level; a categorical
// one keeps its level index, compared for equality only).
std::vector<double> unitCoordinates(const std::vector<DesignAxis>& axes,
                                    const std::vector<double>& x);
// The evaluation nearest x in those coordinates (a categorical axis: distance 0 or 1); the
// first of equals. `evaluations` must not be empty.
std::size_t nearestObservation(const std::vector<DesignAxis>& axes,
                               const std::vector<Observation>& evaluations,
                               const std::vector<double>& x);

struct Prediction {
  double mean = 0.0, sd = 0.0;
};

// Gaussian process on the standardized objective, its mean level uncertain (a constant term
// of the kernel): squared-exponential kernel over
// the axes scaled to [0, 1] (categorical: distance 0 or 1), one length scale an axis and a
// signal variance chosen by the largest marginal likelihood (coordinate search on a grid),
// each observation's sigma^2 as its noise.
class Surrogate {
 public:
  Surrogate(std::vector<DesignAxis> axes, std::vector<Observation> data);
  Prediction predict(const std::vector<double>& x) const;
  double lengthScale(std::size_t axis) const { return lengthScales_[axis]; }
  double logMarginalLikelihood() const { return logLikelihood_; }

 private:
  double kernel(const std::vector<double>& a, const std::vector<double>& b) const;
  // Factorizes the covariance for the current hyperparameters; the log marginal likelihood.
  double fit();

  std::vector<DesignAxis> axes_;
  std::vector<Observation> data_;
  std::vector<std::vector<double>> inputs_;  // scaled
  double offset_ = 0.0, scale_ = 1.0;        // value = offset + scale * standardized
  std::vector<double> lengthScales_;
  double signalVariance_ = 1.0;
  Eigen::LLT<Eigen::MatrixXd> covariance_;  // of the standardized observations
  Eigen::VectorXd weights_;                 // covariance^-1 standardized values
  double logLikelihood_ = 0.0;
};

// Expected improvement below `best` of a normal prediction (minimization).
double expectedImprovement(const Prediction& p, double best);

// Design `index` (from 0) of a sequence that fills the space: a Halton sequence over the
// continuous axes, the discrete axes' levels taken in turn.
std::vector<double> spaceFillingDesign(const std::vector<DesignAxis>& axes, int index);

struct SearchStep {
  std::vector<double> x;
  double expectedImprovement = 0.0;  // of this proposal; infinity for a space-filling design
};

// The next design to evaluate given the evaluations so far (space-filling while there are
// fewer than settings.initialDesigns); empty x: converged (the expected improvement is below
// the stop) or the budget is spent.
// `feasible` (optional) is asked of the best candidates in turn until one passes (a design
// whose particles do not fit its cavity cannot be evaluated).
SearchStep proposeDesign(const std::vector<DesignAxis>& axes,
                         const std::vector<Observation>& evaluations,
                         const SearchSettings& settings,
                         const std::function<bool(const std::vector<double>&)>& feasible = {});

// The best design: the evaluation of lowest surrogate mean (not of lowest noisy value), with
// the surrogate's prediction there.
struct BestDesign {
  std::size_t index = 0;
  Prediction prediction;
};
BestDesign bestDesign(const std::vector<DesignAxis>& axes,
                      const std::vector<Observation>& evaluations);

// The whole loop against `evaluate` (tests; the verb runs the steps itself so that each
// evaluation is cached): evaluations in order, and whether it converged before the budget.
struct SearchResult {
  std::vector<Observation> evaluations;
  BestDesign best;
  bool converged = false;
};
SearchResult minimize(const std::vector<DesignAxis>& axes,
                      const std::function<Observation(const std::vector<double>&)>& evaluate,
                      const SearchSettings& settings);

}  // namespace granudamp

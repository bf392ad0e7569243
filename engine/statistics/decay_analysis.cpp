#include "decay_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace granudamp {

DecayPeak parabolaVertex(double t0, double x0, double t1, double x1, double t2, double x2) {
  const double slope01 = (x1 - x0) / (t1 - t0), slope12 = (x2 - x1) / (t2 - t1);
  const double curvature = (slope12 - slope01) / (t2 - t0);
  const double time = 0.5 * (t0 + t1) - slope01 / (2.0 * curvature);
  return {time, x1 + (time - t1) * (slope01 + curvature * (time - t0))};
}

namespace {

// The largest peak from which on every cycle's relative speed is under `fraction` of its
// velocity amplitude (see DecayAnalysis::stickAmplitude).
double stickAmplitude(const DecayAnalysis& analysis, double fraction) {
  const std::vector<double>& speed = analysis.cycleRelativeSpeed;
  const bool hasBed = std::any_of(speed.begin(), speed.end(), [](double s) { return s != 0.0; });
  if (!hasBed) return std::numeric_limits<double>::quiet_NaN();
  std::size_t firstStuck = speed.size();
  while (firstStuck > 0 &&
         speed[firstStuck - 1] < fraction * analysis.cycleVelocityAmplitude[firstStuck - 1]) {
    --firstStuck;
  }
  if (firstStuck == speed.size()) return std::numeric_limits<double>::quiet_NaN();
  return analysis.peakAmplitude[firstStuck];
}

}  // namespace

void DecayTracker::CycleSums::add(const CycleSums& later) {
  squareTime += later.squareTime;
  time += later.time;
  maxCavitySpeed = std::max(maxCavitySpeed, later.maxCavitySpeed);
}

DecayTracker::DecayTracker(DecaySettings settings) : settings_(settings) {}

void DecayTracker::add(double t, double x, double bedRelativeSpeed) {
  if (end_ != DecayEnd::Running) return;
  const Sample sample{t, x};
  if (!started_) {
    start(sample);
    return;
  }
  const double dt = t - previous_.t;
  afterMax_.squareTime += bedRelativeSpeed * bedRelativeSpeed * dt;
  afterMax_.time += dt;
  afterMax_.maxCavitySpeed = std::max(afterMax_.maxCavitySpeed, std::abs(x - previous_.x) / dt);
  followLobe(sample);
  previous_ = sample;
}

void DecayTracker::start(const Sample& sample) {
  started_ = true;
  previous_ = sample;
  high_ = sample.x > 0.0;
  // Inside a lobe, the release is its largest sample so far; below zero, |x| is the reference
  // the first lobe must rise past.
  lobeMax_ = {sample.t, std::abs(sample.x)};
}

void DecayTracker::followLobe(const Sample& sample) {
  const double gap = settings_.hysteresisFraction * lobeMax_.x;
  const bool lobeBegins = !high_ && sample.x > gap;
  if (!high_ && !lobeBegins) return;
  high_ = true;
  if (lobeBegins) {
    lobeBegin_ = sample.t;
    lobeCounts_ = true;
  }
  if (lobeBegins || sample.x > lobeMax_.x) {
    lobeMax_ = sample;
    left_ = previous_;
    hasRight_ = false;
    beforeMax_.add(afterMax_);
    afterMax_ = {};
  } else if (!hasRight_) {
    right_ = sample;
    hasRight_ = true;
  }
  if (sample.x < -settings_.hysteresisFraction * lobeMax_.x) {
    high_ = false;
    closeLobe(sample.t);
  }
}

// The sample that closes a lobe lies below its maximum, so the maximum has a neighbour on each
// side.
void DecayTracker::closeLobe(double closingTime) {
  if (!lobeCounts_) return;
  const DecayPeak peak =
      parabolaVertex(left_.t, left_.x, lobeMax_.t, lobeMax_.x, right_.t, right_.x);
  if (endsDecay(peak, closingTime - lobeBegin_)) return;
  if (!peaks_.empty()) {
    cycleRelativeSpeed_.push_back(std::sqrt(beforeMax_.squareTime / beforeMax_.time));
    cycleVelocityAmplitude_.push_back(beforeMax_.maxCavitySpeed);
  }
  peaks_.push_back(peak);
  beforeMax_ = afterMax_;
  afterMax_ = {};
}

bool DecayTracker::endsDecay(const DecayPeak& candidate, double lobeDuration) {
  if (peaks_.empty()) return false;
  if (candidate.amplitude < settings_.floorFraction * peaks_.front().amplitude) {
    end_ = DecayEnd::BelowFloor;
    return true;
  }
  if (peaks_.size() < 2) return false;
  const double lastPeriod = peaks_.back().time - peaks_[peaks_.size() - 2].time;
  const double period = candidate.time - peaks_.back().time;
  if (std::abs(period - lastPeriod) > settings_.periodTolerance * lastPeriod ||
      lobeDuration < 0.25 * lastPeriod) {
    end_ = DecayEnd::ErraticCycle;
    return true;
  }
  return false;
}

void DecayTracker::save(ByteWriter& out) const {
  out.value(settings_.hysteresisFraction);
  out.value(settings_.floorFraction);
  out.value(settings_.periodTolerance);
  // Field by field, not as structs with padding, so that equal trackers save equal bytes.
  for (bool flag : {started_, high_, lobeCounts_, hasRight_}) out.value(flag);
  for (const Sample& s : {previous_, lobeMax_, left_, right_}) out.value(s);
  out.value(lobeBegin_);
  for (const CycleSums& sums : {beforeMax_, afterMax_}) out.value(sums);
  out.value(static_cast<int>(end_));
  out.values(peaks_);
  out.values(cycleRelativeSpeed_);
  out.values(cycleVelocityAmplitude_);
}

void DecayTracker::load(ByteReader& in) {
  settings_.hysteresisFraction = in.value<double>();
  settings_.floorFraction = in.value<double>();
  settings_.periodTolerance = in.value<double>();
  for (bool* flag : {&started_, &high_, &lobeCounts_, &hasRight_}) *flag = in.value<bool>();
  for (Sample* s : {&previous_, &lobeMax_, &left_, &right_}) *s = in.value<Sample>();
  lobeBegin_ = in.value<double>();
  for (CycleSums* sums : {&beforeMax_, &afterMax_}) *sums = in.value<CycleSums>();
  const int end = in.value<int>();
  if (end < static_cast<int>(DecayEnd::Running) || end > static_cast<int>(DecayEnd::ErraticCycle)) {
    in.fail("holds an unknown end of a decay");
  }
  end_ = static_cast<DecayEnd>(end);
  in.values(peaks_);
  in.values(cycleRelativeSpeed_);
  in.values(cycleVelocityAmplitude_);
  const std::size_t cycles = peaks_.empty() ? 0 : peaks_.size() - 1;
  if (cycleRelativeSpeed_.size() != cycles || cycleVelocityAmplitude_.size() != cycles) {
    in.fail("holds a decay whose cycles do not match its peaks");
  }
}

double logDecrementDampingRatio(double a1, double a2, int cycles) {
  const double delta = std::log(a1 / a2) / cycles;
  return delta / std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + delta * delta);
}

DecayAnalysis analyzeDecay(const DecayTracker& tracker, double stickFraction) {
  DecayAnalysis analysis;
  const std::vector<DecayPeak>& peaks = tracker.peaks();
  for (const DecayPeak& peak : peaks) {
    analysis.peakTime.push_back(peak.time);
    analysis.peakAmplitude.push_back(peak.amplitude);
  }
  for (std::size_t i = 0; i + 1 < peaks.size(); ++i) {
    const double a1 = peaks[i].amplitude, a2 = peaks[i + 1].amplitude;
    analysis.ratioAmplitude.push_back(std::sqrt(a1 * a2));
    analysis.equivalentDampingRatio.push_back(logDecrementDampingRatio(a1, a2));
    analysis.dampedFrequency.push_back(1.0 / (peaks[i + 1].time - peaks[i].time));
  }
  analysis.cycleRelativeSpeed = tracker.cycleRelativeSpeed();
  analysis.cycleVelocityAmplitude = tracker.cycleVelocityAmplitude();
  analysis.stickAmplitude = stickAmplitude(analysis, stickFraction);
  analysis.end = tracker.end();
  return analysis;
}

}  // namespace granudamp

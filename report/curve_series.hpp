#pragma once
// A study's curves, typed: built once from the outcome and read by the report writer
// (report.json's "curves"), the plots and the paper's findings. A finished study reported
// from disk is read back into the same type (curveSeriesOfReport), and only then.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "interval.hpp"
#include "study_outcome.hpp"
#include "study_plan.hpp"

namespace granudamp {

struct CurvePoint {
  double x = 0.0;
  bool measured = false;  // false: the point, or its peak's search, failed: no value
  Interval rms;           // m
  bool converged = false, multistable = false;
  // A peak study's point is the curve's peak at x: where it lies (Hz; [low, high] holds every
  // candidate) and how the search found it.
  double frequency = 0.0, frequencyLow = 0.0, frequencyHigh = 0.0;
  bool bracketed = false, widened = false;
  int candidates = 0;
  double runnerUp = 1.0;  // the precision that would single the peak out (StudyPeak)
};

struct CurveSeries {
  std::string label;  // as a legend says it (curveLabel)
  std::string curve;  // the study's curve
  SweepDirection direction = SweepDirection::Up;
  bool peaks = false;  // points are peaks over x (a peak study); else a frequency response
  bool bare = false;   // no particles
  // The curve's case values by dotted path: its own settings over the base case's (a curve
  // that keeps the base's material still names it).
  nlohmann::json settings = nlohmann::json::object();
  std::vector<CurvePoint> points;  // in increasing x
  // A frequency response's maximum refined by the peak search around its grid maximum (x:
  // its frequency); none when not refined or when a point failed.
  std::optional<CurvePoint> refinedPeak;
};

// Every curve and direction of a study, in the plan's order.
std::vector<CurveSeries> curveSeries(const StudyPlan& plan, const StudyOutcome& outcome);

// One curve as report.json's "curves" holds it (x_key and the PNGs' names are the caller's).
nlohmann::json curveJson(const CurveSeries& series);

// A finished study's curves from its report.json (the settings are the curve's first point's
// record, which holds them, over the study's base case; the confidence is the study's). Throws nlohmann::json::exception
// on a report that lacks a key.
std::vector<CurveSeries> curveSeriesOfReport(const nlohmann::json& report);

}  // namespace granudamp

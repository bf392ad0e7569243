#pragma once
// What the findings are judged with: three-valued comparisons of intervals, a tally of
// them into a verdict with the precision that would decide it, where a curve's extremum
// lies, and the frame every finding shares (judgeEach: a finding judged figure by figure on
// the figures' typed curves). Each finding is a unit of its own under findings/.
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "claims.hpp"
#include "curve_series.hpp"

namespace granudamp {

std::string mm(double metres);
std::string percent(double fraction, int digits = 0);
std::string mmWithInterval(const Interval& e);
std::string spreadText(const Interval& e);  // a relative spread: "6% [2%, 9%]"
std::string list(const std::vector<std::string>& parts, const char* separator = "; ");

// What the data say of "a < b": yes when the intervals separate that way, no when they
// separate the other way, undecided otherwise (a tie too: two peaks on one grid point are as
// likely either way until a finer look decides), and always undecided when either has no
// interval.
enum class Tri { Yes, No, Undecided };
Tri below(const Interval& a, const Interval& b);

// The relative half-width at which two values' intervals would just separate.
double separatingPrecision(double a, double b);

// A finding's tally: the verdict of the parts, and the precision the undecided ones need.
struct Tally {
  bool anyNo = false, anyUndecided = false;
  double needed = 1.0;  // the largest relative half-width that would decide every part
  void add(Tri t, double precision = 1.0);
  void add(const Tally& other);
  Tri verdict() const { return anyNo ? Tri::No : anyUndecided ? Tri::Undecided : Tri::Yes; }
};

// The curve's values, in x order.
std::vector<double> values(const CurveSeries& c);
// A curve's peak: its refined peak's value when the study refined it; else the grid's
// largest value, the interval the points' maximumHull (a noisy maximum is not a maximum: a
// neighbour may be the true one).
Interval peakOf(const CurveSeries& c);

// Where a curve's extremum may lie: the x of every point whose interval reaches the best
// one's (max: above the best's low end; min: below the best's high end).
struct Location {
  Interval x;
  double runnerUp = 0.0;  // relative precision that would single the best one out
};
Location locate(const CurveSeries& c, bool maximum);
// Where a frequency response's maximum lies: its refined peak's frequency interval (every
// point the intervals cannot tell from the maximum, probes and grid), else locate's.
Location peakLocation(const CurveSeries& c);
std::string lengthRange(const Location& l);

// Relative spread (max - min) / mean across curves at each x, for curves on the same x, with
// its interval: at least the gap between the highest low end and the lowest high end, at
// most the widest reach of the intervals.
std::vector<Interval> spreads(const std::vector<CurveSeries>& curves);

// "Rises overall" of locations in curve order: no step surely down, and the last surely
// above the first; no when a step is surely down or the last is surely not above the first.
Tri risesOverall(const std::vector<Location>& v);

// Where each curve's smallest peak response lies, in curve order; `parts` gets each one's text.
std::vector<Location> optima(const std::vector<CurveSeries>& curves, std::vector<std::string>& parts);
// The tally of "the optimum rises": its verdict, and the precision that would single out
// each curve's optimum.
Tally optimumRises(const std::vector<Location>& best);

// Curves sorted by one of their settings (mass ratio, radius).
std::vector<CurveSeries> sortedBy(std::vector<CurveSeries> curves, const std::string& key);

ClaimCheck claim(int number, const char* figures, const char* statement);

// The claim's verdict from its tally; an undecided one's evidence ends with what it needs, at
// the intervals' `confidence`.
void setVerdict(ClaimCheck& c, const Tally& t, double confidence);

// A finding judged figure by figure: it holds when it holds on every figure that was run
// and fails when it fails on one; `judge` returns nothing for a figure it cannot judge. A
// figure is judged on its first sweep direction's curves, and only when all its points are
// done. `preface` may name the intervals' confidence as {confidence} ("95%").
struct FigureVerdict {
  Tally tally;
  std::string evidence;
};
using FigureJudge = std::function<std::optional<FigureVerdict>(const std::vector<CurveSeries>&)>;
void judgeEach(ClaimCheck& c, const ReproductionData& data, std::initializer_list<const char*> names,
               const FigureJudge& judge, const std::string& preface, const std::string& needs);

}  // namespace granudamp

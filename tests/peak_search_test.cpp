// study/peak_search on a damped oscillator's resonance with a known maximum and on hand-made
// values: refinement, sweep order, windows, ends of the range, noisy maxima and candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "peak_search.hpp"

namespace granudamp {
namespace {

// |X / a| of a damped oscillator, resonance at 11.13 Hz with zeta = 0.02 (half-width
// 0.22 Hz, narrow against the 0.5 Hz coarse grid): its maximum is at fn sqrt(1 - 2 zeta^2)
// with value 1 / (2 zeta sqrt(1 - zeta^2)).
constexpr double kNatural = 11.13, kZeta = 0.02;
double resonance(double f) {
  const double fn = kNatural, zeta = kZeta, r = f / fn;
  return 1.0 / std::sqrt((1.0 - r * r) * (1.0 - r * r) + (2.0 * zeta * r) * (2.0 * zeta * r));
}
// The resonance measured to within +-`relative` (a zero-width interval when 0).
std::function<Interval(double)> measured(double relative) {
  return [relative](double f) {
    const double v = resonance(f);
    return Interval{v, v * (1.0 - relative), v * (1.0 + relative)};
  };
}

TEST(PeakSearch, RefinesToTheTrueMaximum) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const double peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  int calls = 0;
  const PeakSearchResult r = findPeak(coarse, 0.01, [&calls](double f) {
    ++calls;
    return measured(0.0)(f);
  });
  EXPECT_TRUE(r.bracketed);
  EXPECT_NEAR(r.frequency / fPeak, 1.0, 0.01);
  EXPECT_NEAR(r.value.value / peak, 1.0, 0.001);
  EXPECT_EQ(r.evaluations, calls);
  // The coarse grid alone is over 10% off in value here: the refinement makes it right.
  EXPECT_GT(std::abs(resonance(11.0) / peak - 1.0), 0.1);
  EXPECT_LE(calls, static_cast<int>(coarse.size()) + refinementEvaluations(1.0, 0.01) + 1);
}

TEST(PeakSearch, SweepOrderDoesNotChangeThePeak) {
  const std::vector<double> up = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0};
  const std::vector<double> down(up.rbegin(), up.rend());
  const PeakSearchResult a = findPeak(up, 0.02, measured(0.0));
  const PeakSearchResult b = findPeak(down, 0.02, measured(0.0));
  EXPECT_EQ(a.frequency, b.frequency);
  EXPECT_EQ(a.value.value, b.value.value);
}

// A window around a good guess, spaced half the coarse step, finds the true maximum with
// 4 fewer coarse points and a bracket half as wide to refine.
TEST(PeakSearch, WindowAroundTheExpectedPeakFindsItWithFewerPoints) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const double peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  const PeakSearchResult whole = findPeak(coarse, 0.01, measured(0.0));
  std::vector<double> asked;
  const PeakSearchResult window = findPeak(coarse, 0.01, [&asked](double f) {
    asked.push_back(f);
    return measured(0.0)(f);
  }, 11.1);
  EXPECT_EQ(std::vector<double>(asked.begin(), asked.begin() + 3),
            (std::vector<double>{10.85, 11.1, 11.35}));
  EXPECT_TRUE(window.bracketed);
  EXPECT_EQ(window.coarseEvaluations, 3);
  EXPECT_EQ(window.evaluations, static_cast<int>(asked.size()));
  EXPECT_LE(window.bracketHigh - window.bracketLow, 0.01);
  EXPECT_NEAR(window.frequency / fPeak, 1.0, 0.01);
  EXPECT_NEAR(window.value.value / peak, 1.0, 0.001);
  EXPECT_EQ(whole.coarseEvaluations, 7);
  EXPECT_LE(window.evaluations, whole.evaluations - 5);
}

// A wrong guess costs a point a spacing: the window widens towards the larger values until
// its maximum is inside; at the range's end it stops, unbracketed like the whole pass.
TEST(PeakSearch, WindowAroundAWrongGuessWidensUntilThePeakIsInside) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  std::vector<double> asked;
  const PeakSearchResult window = findPeak(coarse, 0.01, [&asked](double f) {
    asked.push_back(f);
    return measured(0.0)(f);
  }, 12.4);  // kept a spacing inside the range: 12.25
  // 11.0 lies 0.1255 Hz below the peak, 11.25 0.1245 above, but the low side falls slower.
  ASSERT_GE(asked.size(), 8u);
  EXPECT_EQ(std::vector<double>(asked.begin(), asked.begin() + 8),
            (std::vector<double>{12.0, 12.25, 12.5, 11.75, 11.5, 11.25, 11.0, 10.75}));
  EXPECT_EQ(window.coarseEvaluations, 8);
  EXPECT_TRUE(window.bracketed);
  EXPECT_NEAR(window.frequency / fPeak, 1.0, 0.01);
  const std::vector<double> low = {8.0, 8.5, 9.0, 9.5};
  const PeakSearchResult end = findPeak(low, 0.02, measured(0.0), 8.0);
  EXPECT_FALSE(end.bracketed);
  EXPECT_EQ(end.frequency, 9.5);
  EXPECT_EQ(end.evaluations, 7);  // 8.0 to 9.5 by 0.25
}

// At the high end (a band below the resonance) and at the low end (a band above it, falling
// from its first point): the maximum is the end point, unbracketed, found with the coarse pass.
TEST(PeakSearch, MaximumAtTheEndOfTheRangeIsReportedUnbracketed) {
  const auto expectEnd = [](const std::vector<double>& coarse, double peak, double low,
                            double high) {
    const PeakSearchResult r = findPeak(coarse, 0.02, measured(0.0));
    EXPECT_FALSE(r.bracketed) << peak;
    EXPECT_EQ(r.frequency, peak);
    EXPECT_EQ(r.evaluations, 4) << peak;
    EXPECT_EQ(r.bracketLow, low) << peak;
    EXPECT_EQ(r.bracketHigh, high) << peak;
  };
  expectEnd({8.0, 8.5, 9.0, 9.5}, 9.5, 9.0, 9.5);
  expectEnd({13.0, 13.5, 14.0, 14.5}, 13.0, 13.0, 13.5);
}

TEST(PeakSearch, SharpPeakWithNarrowIntervalsKeepsTheBracket) {
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  const PeakSearchResult r = findPeak(coarse, 0.01, measured(1e-6));
  EXPECT_EQ(r.candidates, 1);
  EXPECT_LE(r.bracketHigh - r.bracketLow, 0.01);
  EXPECT_LE(r.value.low, r.value.value);
  EXPECT_GE(r.value.high, r.value.value);
  EXPECT_NEAR(r.value.high / r.value.value, 1.0 + 1e-6, 1e-12);
}

// At +-5% the points within 5% of the maximum cannot be told from it: the frequency
// interval holds every one of them and the value interval their largest ends.
TEST(PeakSearch, NoisyMaximumWidensTheFrequencyIntervalToEveryCandidate) {
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  std::vector<std::pair<double, Interval>> seen;
  const auto response = [&seen](double f) {
    seen.emplace_back(f, measured(0.05)(f));
    return seen.back().second;
  };
  const PeakSearchResult r = findPeak(coarse, 0.01, response);
  const Interval best = measured(0.05)(r.frequency);
  double low = r.frequency, high = r.frequency, valueHigh = 0.0;
  int candidates = 0;
  for (const auto& [f, e] : seen) {
    valueHigh = std::max(valueHigh, e.high);
    if (e.high <= best.low) continue;
    ++candidates;
    low = std::min(low, f);
    high = std::max(high, f);
  }
  EXPECT_GT(candidates, 1);
  EXPECT_EQ(r.candidates, candidates);
  EXPECT_EQ(r.bracketLow, low);
  EXPECT_EQ(r.bracketHigh, high);
  EXPECT_GT(r.bracketHigh - r.bracketLow, 0.05);  // wider than the 0.01 Hz tolerance
  EXPECT_EQ(r.value.high, valueHigh);
  EXPECT_EQ(r.value.low, best.low);  // the best point has the largest low end
}

// A response read from a table of frequencies, `otherwise` elsewhere.
std::function<Interval(double)> tabled(std::vector<std::pair<double, Interval>> table,
                                            Interval otherwise) {
  return [table = std::move(table), otherwise](double f) {
    for (const auto& [at, value] : table) {
      if (at == f) return value;
    }
    return otherwise;
  };
}

// Hand-made values on a coarse grid of 4 with a tolerance wider than the grid (no
// refinement), so every number is known: 11 Hz is the best estimate, but 12 Hz has the larger
// low end (a narrower interval), so valueLow is 12 Hz's and 10 Hz, whose high end is below
// it, cannot be the maximum, although it reaches above 11 Hz's own low end.
TEST(PeakSearch, CandidatesAreJudgedAgainstTheLargestLowEnd) {
  const std::vector<double> coarse = {9.0, 10.0, 11.0, 12.0};
  const PeakSearchResult r = findPeak(coarse, 5.0,
                                      tabled({{10.0, {4.5, 3.0, 5.5}},
                                              {11.0, {6.0, 4.0, 8.0}},
                                              {12.0, {5.9, 5.7, 6.1}}},
                                             {1.0, 0.9, 1.1}));
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(r.evaluations, 4);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.value.value, 6.0);
  EXPECT_EQ(r.value.low, 5.7);
  EXPECT_EQ(r.value.high, 8.0);
  EXPECT_EQ(r.candidates, 2);  // 11 and 12 Hz
  EXPECT_EQ(r.bracketLow, 10.0);  // the bracket itself, [f(i-1), f(i+1)]
  EXPECT_EQ(r.bracketHigh, 12.0);
  EXPECT_FALSE(r.widened);
}

// An unbracketed noisy maximum: the coarse maximum at the upper end, a point two steps
// below reaching it, so the interval is widened beyond the end's neighbours.
TEST(PeakSearch, UnbracketedNoisyMaximumIsWidened) {
  const std::vector<double> coarse = {9.0, 10.0, 11.0, 12.0};
  const PeakSearchResult r = findPeak(
      coarse, 0.01,
      tabled({{12.0, {6.0, 5.0, 7.0}}, {10.0, {5.5, 4.5, 6.5}}}, {2.0, 1.8, 2.2}));
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.evaluations, 4);
  EXPECT_EQ(r.frequency, 12.0);
  EXPECT_EQ(r.candidates, 2);
  EXPECT_EQ(r.bracketLow, 10.0);
  EXPECT_EQ(r.bracketHigh, 12.0);
  EXPECT_TRUE(r.widened);
}

TEST(PeakSearch, OnePointAndNoPoints) {
  const std::vector<double> one = {11.0};
  const PeakSearchResult r = findPeak(one, 0.01, measured(0.05));
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.candidates, 1);
  EXPECT_EQ(r.bracketLow, 11.0);
  EXPECT_EQ(r.bracketHigh, 11.0);
  const PeakSearchResult none = findPeak({}, 0.01, measured(0.05));
  EXPECT_EQ(none.evaluations, 0);
}

// A bracket already as narrow as the tolerance is not refined: the coarse points are all
// the search evaluates, and the bracket is [f(i-1), f(i+1)].
TEST(PeakSearch, BracketWithinTheToleranceIsNotRefined) {
  const std::vector<double> coarse = {10.5, 11.0, 11.5};
  EXPECT_EQ(refinementEvaluations(1.0, 1.0), 0);
  EXPECT_GT(refinementEvaluations(1.0, 0.99), 0);
  const PeakSearchResult r = findPeak(coarse, 1.0, measured(0.0));
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(r.evaluations, 3);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.bracketLow, 10.5);
  EXPECT_EQ(r.bracketHigh, 11.5);
  // A hair tighter, and it refines.
  EXPECT_GT(findPeak(coarse, 0.99, measured(0.0)).evaluations, 3);
}

// Two points: the larger is at an end whichever it is, so the peak is not bracketed; the
// interval is the grid, and nothing is refined.
TEST(PeakSearch, TwoPointGridIsNeverBracketed) {
  for (const std::vector<double>& coarse :
       {std::vector<double>{10.0, 11.0}, std::vector<double>{11.0, 12.0}}) {
    const PeakSearchResult r = findPeak(coarse, 0.01, measured(0.0));
    EXPECT_FALSE(r.bracketed);
    EXPECT_EQ(r.evaluations, 2);
    EXPECT_EQ(r.frequency, 11.0);  // the one nearer the resonance, at 11.13 Hz
    EXPECT_EQ(r.bracketLow, coarse[0]);
    EXPECT_EQ(r.bracketHigh, coarse[1]);
  }
}

// Two equal maxima a grid step apart (a flat top): both are candidates, whichever the
// search settles on, and the frequency interval spans both.
TEST(PeakSearch, TiedCoarseMaximaAreBothCandidates) {
  const std::vector<double> coarse = {10.0, 10.5, 11.0, 11.5, 12.0};
  const auto flatTop = [](double f) {
    const double v = f >= 10.5 && f <= 11.0 ? 2.0 : 1.0;
    return Interval{v, v - 0.1, v + 0.1};
  };
  const PeakSearchResult r = findPeak(coarse, 0.01, flatTop);
  EXPECT_EQ(r.value.value, 2.0);
  EXPECT_LE(r.bracketLow, 10.5);
  EXPECT_GE(r.bracketHigh, 11.0);
  EXPECT_GE(r.candidates, 2);
  EXPECT_EQ(r.value.low, 1.9);
  EXPECT_EQ(r.value.high, 2.1);
}

}  // namespace
}  // namespace granudamp

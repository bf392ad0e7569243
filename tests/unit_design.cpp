// The design search (study/design_search): the surrogate against known functions, and the
// optimizer on synthetic noisy objectives with a known minimum, continuous and discrete; and
// the design file's own keys read on the one validator (loader/design_loader).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "design_loader.hpp"
#include "design_search.hpp"
#include "validator.hpp"

namespace granudamp {
namespace {

DesignAxis continuous(const char* key, double low, double high) {
  DesignAxis a;
  a.key = key;
  a.low = low;
  a.high = high;
  return a;
}

// Noise-free data: the surrogate goes through it, and is least sure far from it.
TEST(Surrogate, InterpolatesExactDataAndWidensAwayFromIt) {
  const std::vector<DesignAxis> axes = {continuous("x", 0.0, 1.0)};
  std::vector<Observation> data;
  for (const double x : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    data.push_back(Observation{{x}, std::sin(6.0 * x), 1e-6});
  }
  const Surrogate s(axes, data);
  for (const Observation& o : data) {
    EXPECT_NEAR(s.predict(o.x).mean, o.value, 1e-4);
    EXPECT_LT(s.predict(o.x).sd, 1e-3);
  }
  // Between the data it follows the function (a smooth one), and it is less sure there.
  EXPECT_NEAR(s.predict({0.4}).mean, std::sin(2.4), 0.05);
  EXPECT_GT(s.predict({0.4}).sd, s.predict({0.3}).sd);
  EXPECT_GT(s.predict({2.0}).sd, 10.0 * s.predict({0.4}).sd);
}

// Noisy data: the surrogate smooths it (it does not chase each value) and its band at a
// data point is narrower than that point's own noise.
TEST(Surrogate, SmoothsNoisyDataWithinTheNoise) {
  const std::vector<DesignAxis> axes = {continuous("x", 0.0, 1.0)};
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<Observation> data;
  for (int k = 0; k <= 20; ++k) {
    const double x = k / 20.0;
    data.push_back(Observation{{x}, 2.0 * x + noise(random), 0.2});
  }
  const Surrogate s(axes, data);
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const double x = k / 20.0;
    worst = std::max(worst, std::abs(s.predict({x}).mean - 2.0 * x));
    EXPECT_LT(s.predict({x}).sd, 0.2);
  }
  EXPECT_LT(worst, 0.2);  // the noise is 0.2 a point; the fit is closer than that
}

TEST(ExpectedImprovement, ClosedFormValues) {
  // At the incumbent with sd 1: sd * phi(0) = 0.3989.
  EXPECT_NEAR(expectedImprovement(Prediction{1.0, 1.0}, 1.0), 0.398942, 1e-6);
  // A sure improvement of 0.5: 0.5.
  EXPECT_DOUBLE_EQ(expectedImprovement(Prediction{0.5, 0.0}, 1.0), 0.5);
  // Far worse and sure: nothing.
  EXPECT_EQ(expectedImprovement(Prediction{3.0, 0.0}, 1.0), 0.0);
  // gain 1, sd 1: Phi(1) + phi(1) = 0.841345 + 0.241971.
  EXPECT_NEAR(expectedImprovement(Prediction{0.0, 1.0}, 1.0), 1.083316, 1e-6);
}

// A noisy objective of known minimum, with its evaluations counted.
struct Synthetic {
  std::function<double(const std::vector<double>&)> f;
  double sigma;
  std::mt19937_64 random{11};
  int calls = 0;

  Observation operator()(const std::vector<double>& x) {
    ++calls;
    std::normal_distribution<double> noise(0.0, sigma);
    return Observation{x, f(x) + noise(random), sigma};
  }
};

// 1-D: a resonance-like valley at 0.62 on [0.2, 1.2] (like a peak against cavity length),
// 3% noise: found within 0.05 in at most 20 evaluations, where a grid at that resolution
// would need 20 and still not average the noise.
TEST(DesignSearch, FindsTheMinimumOfANoisyOneDimensionalObjective) {
  const std::vector<DesignAxis> axes = {continuous("cavity.length", 0.2, 1.2)};
  Synthetic objective{[](const std::vector<double>& x) {
                        const double d = x[0] - 0.62;
                        return 1.0 + 4.0 * d * d + 0.3 * std::abs(d);
                      },
                      0.03};
  SearchSettings settings;
  settings.budget = 20;
  const SearchResult r =
      minimize(axes, [&](const std::vector<double>& x) { return objective(x); }, settings);
  const std::vector<double>& best = r.evaluations[r.best.index].x;
  EXPECT_NEAR(best[0], 0.62, 0.05);
  EXPECT_LE(objective.calls, 20);
  // The best design's prediction is honest: within three of its sd of the true value.
  EXPECT_LT(std::abs(r.best.prediction.mean - objective.f(best)), 3.0 * r.best.prediction.sd + 0.01);
}

// 2-D with a discrete variable (a radius from a list): the best level and the best length,
// which moves with the level, are both found.
TEST(DesignSearch, FindsTheBestLevelAndLengthWithADiscreteVariable) {
  DesignAxis radius;
  radius.key = "particles.radius";
  radius.levels = {0.003, 0.005, 0.0065};
  const std::vector<DesignAxis> axes = {continuous("cavity.length", 0.048, 0.120), radius};
  const auto f = [](const std::vector<double>& x) {
    const double level = x[1] == 0.003 ? 0.3 : x[1] == 0.005 ? 0.0 : 0.15;
    const double optimum = 0.056 + 2.0 * (x[1] - 0.003);  // longer for larger spheres
    const double d = (x[0] - optimum) / 0.072;
    return 1.0 + level + 3.0 * d * d;
  };
  Synthetic objective{f, 0.02};
  SearchSettings settings;
  settings.budget = 30;
  const SearchResult r =
      minimize(axes, [&](const std::vector<double>& x) { return objective(x); }, settings);
  const std::vector<double>& best = r.evaluations[r.best.index].x;
  EXPECT_EQ(best[1], 0.005);
  EXPECT_NEAR(best[0], 0.060, 0.006);  // within one 8 mm grid step of the optimum
}

// Once no candidate is expected to gain more than a tenth of the noise, the search stops
// before the budget; the same evaluations propose the same designs (no randomness).
TEST(DesignSearch, StopsWhenNothingIsExpectedToImproveAndIsDeterministic) {
  const std::vector<DesignAxis> axes = {continuous("x", 0.0, 1.0)};
  Synthetic objective{[](const std::vector<double>& x) { return (x[0] - 0.5) * (x[0] - 0.5); },
                      0.05};
  SearchSettings settings;
  settings.budget = 60;
  const SearchResult r =
      minimize(axes, [&](const std::vector<double>& x) { return objective(x); }, settings);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(static_cast<int>(r.evaluations.size()), 60);
  const SearchStep again = proposeDesign(axes, std::vector<Observation>(r.evaluations.begin(),
                                                                         r.evaluations.begin() + 8),
                                         settings);
  const SearchStep once = proposeDesign(axes, std::vector<Observation>(r.evaluations.begin(),
                                                                        r.evaluations.begin() + 8),
                                        settings);
  EXPECT_EQ(again.x, once.x);
  EXPECT_EQ(again.x, r.evaluations[8].x);
}

// The problems of a design file whose variables and budget are valid, `extra` added to its
// top-level keys (a later key replaces an earlier one of the same name); `name` names the file.
std::vector<std::string> designProblems(const std::string& name, const std::string& extra) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << R"({"kind": "design", "budget": {"points": 15},
      "variables": {"cavity.length": {"from": 0.03, "to": 0.09}})"
                      << extra << "}";
  std::vector<std::string> problems;
  try {
    readDesignFile(path, {});
  } catch (const CaseError& e) {
    problems = e.problems();
  }
  std::filesystem::remove(path);
  return problems;
}

bool holds(const std::vector<std::string>& problems, const std::string& line) {
  return std::find(problems.begin(), problems.end(), line) != problems.end();
}

// A misspelt key gets the nearest known one, like case and study files: at the top level,
// in a section of the design's own keys, among the design variables and in a variable.
TEST(DesignFile, UnknownKeyGetsTheNearestKeyWithFileAndKey) {
  const std::string file = "unit_design_unknown_key.json";
  const std::string at = (std::filesystem::temp_directory_path() / file).string() + ": ";
  const std::vector<std::string> problems = designProblems(
      file, R"(, "budjet": {"points": 15}, "search": {"stop_fractoin": 0.1},
                "variables": {"cavity.lenght": {"from": 0.03, "to": 0.09},
                              "particles.radius": {"from": 2e-3, "to": 3e-3, "levls": [2e-3]}})");
  EXPECT_TRUE(holds(problems, at + "/budjet: unknown key; did you mean 'budget'?"));
  EXPECT_TRUE(holds(problems, at + "/search/stop_fractoin: unknown key; did you mean "
                                   "'search.stop_fraction'?"));
  EXPECT_TRUE(holds(problems, at + "/variables/cavity.lenght: not a design variable; did you "
                                   "mean 'cavity.length'?"));
  EXPECT_TRUE(holds(problems,
                    at + "/variables/particles.radius/levls: unknown key; did you mean 'levels'?"));
  // Far from every key: what the section has, as before.
  EXPECT_TRUE(holds(designProblems(file, R"(, "constraints": {"zzzzzzzzzz": 1})"),
                    at + "/constraints/zzzzzzzzzz: unknown key; the constraint is max_mass_ratio"));
  EXPECT_TRUE(holds(designProblems(file, R"(, "variables": {"primary.mass": {"from": 1}})"),
                    at + "/variables/primary.mass: not a design variable; one of cavity.length, "
                         "cavity.height, cavity.width, particles.count, particles.mass_ratio, "
                         "particles.radius, particles.material"));
  EXPECT_EQ(problems.size(), 4u);
}

// A value of the wrong type is refused by its key's rule, with what was given.
TEST(DesignFile, WrongTypeIsRefusedByTheKeysRule) {
  const std::string file = "unit_design_wrong_type.json";
  const std::string at = (std::filesystem::temp_directory_path() / file).string() + ": ";
  const std::vector<std::string> problems = designProblems(
      file, R"(, "title": 5, "search": {"initial_designs": 2.5}, "budget": {"points": "15"},
                "constraints": {"max_mass_ratio": "high"})");
  EXPECT_TRUE(holds(problems, at + "/title: must be a string, got 5"));
  EXPECT_TRUE(holds(problems, at + "/search/initial_designs: must be an integer >= 2, got 2.5"));
  EXPECT_TRUE(holds(problems, at + "/budget/points: must be an integer >= 1 (simulated points "
                                   "over the whole search), got \"15\""));
  EXPECT_TRUE(holds(problems,
                    at + "/constraints/max_mass_ratio: must be a number > 0, got \"high\""));
  EXPECT_EQ(problems.size(), 4u);
  EXPECT_TRUE(holds(designProblems(file, R"(, "budget": 15)"),
                    at + "/budget: must be {points, core_seconds}, got 15"));
  EXPECT_TRUE(holds(designProblems(file, R"(, "objective": "mean")"),
                    at + "/objective: must be \"peak\" (the peak r.m.s. over the band) or "
                         "\"band_rms\" (the r.m.s. over the band), got \"mean\""));
}

// A valid file: its keys as read, and the search's settings where the file gives them.
TEST(DesignFile, ValidFileIsRead) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "unit_design_valid.json").string();
  std::ofstream(path) << R"({"kind": "design", "title": "t", "objective": "band_rms",
      "variables": {"cavity.length": {"from": 0.03, "to": 0.09},
                    "particles.radius": {"levels": [0.002, 0.003]},
                    "particles.material": {"levels": ["steel", "lead"]}},
      "budget": {"points": 15, "core_seconds": 60}, "search": {"initial_designs": 3}})";
  const DesignPlan plan = readDesignFile(path, {"particles.radius=0.0025"});
  std::filesystem::remove(path);
  EXPECT_EQ(plan.title, "t");
  EXPECT_EQ(plan.objective, DesignObjective::BandRms);
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].low, 0.03);
  EXPECT_EQ(plan.axes[0].high, 0.09);
  EXPECT_TRUE(plan.axes[1].categorical);
  EXPECT_EQ(plan.axes[1].levels, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(plan.labels[1], (std::vector<std::string>{"steel", "lead"}));
  EXPECT_EQ(plan.fixed, nlohmann::json({{"particles.radius", 0.0025}}));
  EXPECT_EQ(plan.budgetPoints, 15);
  EXPECT_EQ(plan.budgetCoreSeconds, 60.0);
  EXPECT_EQ(plan.search.initialDesigns, 3);
  EXPECT_EQ(plan.search.stopFraction, SearchSettings{}.stopFraction);
}

}  // namespace
}  // namespace granudamp

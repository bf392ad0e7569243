// The reproduction page (report/reproduction_page) written from synthetic reports: the
// warnings of a study's points by code, and the confidence level its intervals were made at.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "reproduction_page.hpp"
#include "synthetic_report.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::kFrequencies;
using testing::report;

// A synthetic study's resolved settings, as much of them as the page reads.
json studySettings(const json& steadyState) {
  return {{"steady_state", steadyState}, {"base_case", json::object()},
          {"fidelity", "preview"},
          {"x", {{"key", "excitation.frequency"}, {"values", kFrequencies}}},
          {"curves", json::array({{{"label", "lambda = 0.092"}, {"set", json::object()}}})}};
}

// The page written from `data` (in a folder of its own, removed after), as text.
std::string page(const ReproductionData& data) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-page-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(writeReproductionPage(dir.string(), data, {}));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove_all(dir);
  return text;
}

// The page says which warnings a study's points carry, how many of them, with one message.
TEST(ReproductionPage, CountsTheStudysWarningsByCode) {
  ReproductionData data;
  json r = report({{"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  const json precise = json::array();
  const json short_ = json::array({{{"code", "not_precise"}, {"message", "short of +-5%"},
                                     {"value", 0.08}, {"limit", 0.05}}});
  r["points"] = json::array({{{"warnings", short_}}, {{"warnings", precise}}, {{"warnings", short_}}});
  r["study"] = studySettings({{"precision", 0.05}});
  data.studies["fig5a"] = r;
  EXPECT_NE(page(data).find("<b>not_precise</b> on 2 of 3 points, e.g. short of +-5%"),
            std::string::npos);
  // Two warnings of one code on a point (the particles' stiffness and the walls') count once:
  // never more points than the figure has.
  const json twice = json::array({{{"code", "stiffness_material"}, {"message", "particles"}},
                                  {{"code", "stiffness_material"}, {"message", "walls"}}});
  r["points"] = json::array({{{"warnings", twice}}, {{"warnings", twice}}, {{"warnings", precise}}});
  data.studies["fig5a"] = r;
  EXPECT_NE(page(data).find("<b>stiffness_material</b> on 2 of 3 points, e.g. particles"),
            std::string::npos);
  // Where the base case keeps Table 1's stiffnesses, the paper's own choice, the same warning
  // is the figure's: said once as the paper's, without a count of points.
  r["study"]["base_case"] = {{"contact", {{"stiffness_particle", 1e7}, {"stiffness_wall", 1.3e7}}}};
  data.studies["fig5a"] = r;
  const std::string paper = page(data);
  EXPECT_NE(paper.find("<b>stiffness_material</b> (the paper's choice: Table 1's stiffnesses"),
            std::string::npos);
  EXPECT_EQ(paper.find("stiffness_material</b> on "), std::string::npos);
  r["study"]["base_case"]["contact"]["stiffness_wall"] = 2e7;  // not the paper's
  data.studies["fig5a"] = r;
  EXPECT_NE(page(data).find("<b>stiffness_material</b> on 2 of 3 points"), std::string::npos);
}

// The introduction names the level the studies' intervals were made at (their
// steady_state.confidence): 90% where a study asked for 0.9, and both levels where two studies
// differ; a study that names none was made at the default.
TEST(ReproductionPage, NamesTheConfidenceTheStudiesAskedFor) {
  ReproductionData data;
  json r = report({{"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  r["study"] = studySettings({{"precision", 0.05}, {"confidence", 0.9}});
  data.studies["fig5a"] = r;
  const std::string ninety = page(data);
  EXPECT_NE(ninety.find("Every point carries a 90% confidence interval"), std::string::npos);
  EXPECT_EQ(ninety.find("95%"), std::string::npos);
  r["study"] = studySettings({{"precision", 0.05}});
  data.studies["fig7"] = r;
  EXPECT_NE(page(data).find("Every point carries a 90% or 95% confidence interval"),
            std::string::npos);
}

}  // namespace
}  // namespace granudamp

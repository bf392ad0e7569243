// The reproduction page (report/reproduction_page) written from a synthetic report: the
// warnings of a study's points by code.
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

// The page says which warnings a study's points carry, how many of them, with one message.
TEST(ReproductionPage, CountsTheStudysWarningsByCode) {
  ReproductionData data;
  json r = report({{"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  const json precise = json::array();
  const json short_ = json::array({{{"code", "not_precise"}, {"message", "short of +-5%"},
                                     {"value", 0.08}, {"limit", 0.05}}});
  r["points"] = json::array({{{"warnings", short_}}, {{"warnings", precise}}, {{"warnings", short_}}});
  r["study"] = {{"steady_state", {{"precision", 0.05}}}, {"base_case", json::object()},
                {"fidelity", "preview"},
                {"x", {{"key", "excitation.frequency"}, {"values", kFrequencies}}},
                {"curves", json::array({{{"label", "lambda = 0.092"}, {"set", json::object()}}})}};
  data.studies["fig5a"] = r;
  const fs::path dir = fs::temp_directory_path() / ("granudamp-page-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(writeReproductionPage(dir.string(), data, {}));
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove_all(dir);
  EXPECT_NE(page.find("<b>not_precise</b> on 2 of 3 points, e.g. short of +-5%"), std::string::npos);
}

}  // namespace
}  // namespace granudamp

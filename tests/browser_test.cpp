// What `reproduce fig5a` left (the reproduce_fig5a test): report.json in the contract's shape,
// and the page in a real headless browser (Debian's chromium): every image loads and nothing
// overflows. Without chromium the browser part skips with a warning, and fails under CI=true.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "png_io.hpp"

namespace {

using namespace granudamp_test;

bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// Without chromium the browser checks cannot run: said loudly, and a failure under CI=true,
// where scripts/install-deps.sh --tests installs it (a silent skip there would hide a gap).
#define REQUIRE_CHROMIUM()                                                                 \
  do {                                                                                     \
    if (!haveChromium()) {                                                                 \
      const char* ci = std::getenv("CI");                                                  \
      if (ci && std::string(ci) == "true") FAIL() << "chromium is missing under CI=true";  \
      std::fprintf(stderr, "WARNING: chromium is not installed: the page is NOT checked "   \
                           "in a browser (scripts/install-deps.sh --tests installs it)\n"); \
      GTEST_SKIP() << "chromium is not installed";                                         \
    }                                                                                      \
  } while (false)

TEST_F(ReproduceVerb, ReproductionReportHasTheFiguresPointsAndFindings) {
  std::ifstream in(fs::path(GRANUDAMP_REPRODUCTION) / "report.json");
  ASSERT_TRUE(in) << "run the reproduce_fig5a test first";
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["points"].size(), 63u);  // 3 curves x 21 frequencies
  ASSERT_EQ(report["curves"].size(), 3u);
  for (const auto& c : report["curves"]) {
    EXPECT_TRUE(fs::exists(fs::path(GRANUDAMP_REPRODUCTION) / c["png"].get<std::string>()));
  }
  EXPECT_EQ(report["findings"][0]["verdict"], "PASS") << report["findings"][0]["evidence"];
}

TEST_F(ReproduceVerb, ReproductionPageLoadsEveryImageAndFits) {
  REQUIRE_CHROMIUM();
  const fs::path page = fs::path(GRANUDAMP_REPRODUCTION) / "index.html";
  ASSERT_TRUE(fs::exists(page)) << "run the reproduce_fig5a test first";
  const std::string browser =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,1024 "
      "--virtual-time-budget=10000 ";
  const std::string dom = (dir_ / "dom.html").string();
  ASSERT_EQ(std::system((browser + "--dump-dom file://" + page.string() + " >" + dom +
                         " 2>/dev/null").c_str()), 0);
  const std::string text = slurp(dom);
  std::smatch loaded, overflow;
  ASSERT_TRUE(std::regex_search(text, loaded, std::regex("data-images-loaded=\"(\\d+)/(\\d+)\"")))
      << text.substr(0, 400);
  EXPECT_GT(std::stoi(loaded[2]), 0);
  EXPECT_EQ(loaded[1], loaded[2]) << "images that did not load";
  ASSERT_TRUE(std::regex_search(text, overflow, std::regex("data-overflow=\"(\\w+)\"")));
  EXPECT_EQ(overflow[1], "no");

  const fs::path shot = dir_ / "page.png";
  ASSERT_EQ(std::system((browser + "--screenshot=" + shot.string() + " file://" + page.string() +
                         " >/dev/null 2>&1").c_str()), 0);
  const granudamp::Image image = granudamp::readPng(shot.string());
  EXPECT_EQ(image.width, 1280);
  int distinct = 0;
  const std::uint8_t* first = image.pixel(0, 0);
  for (int r = 0; r < image.height; r += 7) {
    for (int c = 0; c < image.width; c += 7) distinct += image.pixel(c, r)[0] != first[0];
  }
  EXPECT_GT(distinct, 500);  // the page drew something, not a blank screen
}

// Figure 6(b) as a looping video on the page (the reproduce_fig6b_short test's folder): in a
// real browser the video loads and its time advances.
TEST_F(ReproduceVerb, Figure6VideoLoadsAndPlays) {
  REQUIRE_CHROMIUM();
  const fs::path page = fs::path(GRANUDAMP_REPRODUCTION_FIG6) / "index.html";
  ASSERT_TRUE(fs::exists(page)) << "run the reproduce_fig6b_short test first";
  const std::string text = slurp(page);
  EXPECT_NE(text.find("<video src=\"fig6b/frames/flow.mp4\" poster=\"fig6b/frames/contact_sheet.png\""),
            std::string::npos);
  const std::string dom = (dir_ / "dom.html").string();
  ASSERT_EQ(std::system(("chromium --headless --no-sandbox --disable-gpu --window-size=1280,1024 "
                         "--virtual-time-budget=10000 --dump-dom file://" + page.string() + " >" +
                         dom + " 2>/dev/null").c_str()), 0);
  const std::string state = slurp(dom);
  std::smatch playing;
  ASSERT_TRUE(std::regex_search(state, playing, std::regex("data-videos-playing=\"(\\d+)/(\\d+)\"")));
  EXPECT_EQ(playing[2], "1");
  EXPECT_EQ(playing[1], "1") << "the video did not load, or its time did not advance";
}

}  // namespace

// What `reproduce fig5a` left (the reproduce_fig5a test): report.json in the contract's shape,
// and the page in a real headless browser (Debian's chromium): every image loads and nothing
// overflows. What `reproduce fig6b` left (reproduce_fig6b_short): its video plays, and a
// screenshot of its contact sheet, two of its frames and the same two frames of its video
// shows one colour bar on the sheet and the trace's cursor where each frame's time puts it.
// Without chromium the browser part skips with a warning, and fails under CI=true.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "frame_renderer.hpp"
#include "marker_pixels.hpp"
#include "png_io.hpp"
#include "video_encoder.hpp"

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
  int grid = 0, refining = 0;
  for (const auto& p : report["points"]) {
    grid += p["role"] == "sweep";
    refining += p["role"] == "refine";
  }
  EXPECT_EQ(grid, 63);  // 3 curves x 21 frequencies
  EXPECT_GE(refining, 3) << "each curve's peak refined";
  ASSERT_EQ(report["curves"].size(), 3u);
  for (const auto& c : report["curves"]) {
    EXPECT_TRUE(fs::exists(fs::path(GRANUDAMP_REPRODUCTION) / c["png"].get<std::string>()));
    ASSERT_TRUE(c.contains("peak")) << c["label"];
    EXPECT_LE(c["peak"]["frequency_low"].get<double>(), c["peak"]["frequency"].get<double>());
    EXPECT_GE(c["peak"]["frequency_high"].get<double>(), c["peak"]["frequency"].get<double>());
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
  EXPECT_NE(text.find("<th>refined peak</th>"), std::string::npos) << "the refined peaks' table";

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

// Figure 6(b)'s contact sheet at (0, 0); under it two of its PNG frames side by side, and
// under those the same two frames of flow.mp4 (media fragments seek each video to its frame):
// one page, each image at its own pixel size, one screenshot for the tests below.
struct Figure6Screenshot {
  granudamp::Image image;
  nlohmann::json frames;  // frames.json
  int sheetWidth = 0, sheetHeight = 0, frameWidth = 0, frameHeight = 0;
  std::array<std::size_t, 2> shown{};  // the frames, earlier first
};

const Figure6Screenshot& figure6Screenshot() {
  static std::optional<Figure6Screenshot> shot;
  if (shot) return *shot;
  const fs::path frames = fs::path(GRANUDAMP_REPRODUCTION_FIG6) / "fig6b" / "frames";
  Figure6Screenshot s;
  s.frames = nlohmann::json::parse(slurp(frames / "frames.json"));
  s.sheetWidth = s.frames["contact_sheet"]["width"];
  s.sheetHeight = s.frames["contact_sheet"]["height"];
  s.frameWidth = s.frames["width"];
  s.frameHeight = s.frames["height"];
  const std::size_t count = s.frames["frames"].size();
  s.shown = {count / 4, 3 * count / 4};
  const auto at = [](int left, int top) {
    return " style=\"position: absolute; left: " + std::to_string(left) +
           "px; top: " + std::to_string(top) + "px\"";
  };
  std::string page =
      "<!doctype html><html><body style=\"margin: 0; background: #fff\">\n<img src=\"" +
      (frames / "contact_sheet.png").string() + "\"" + at(0, 0) + ">\n";
  for (std::size_t i = 0; i < 2; ++i) {
    const int left = static_cast<int>(i) * s.frameWidth;
    page += "<img src=\"" +
            (frames / s.frames["frames"][s.shown[i]]["file"].get<std::string>()).string() + "\"" +
            at(left, s.sheetHeight) + ">\n";
    // Mid-frame, so that the frame shown is this one and not its neighbour.
    const double time = (static_cast<double>(s.shown[i]) + 0.5) / granudamp::kVideoFramesPerSecond;
    page += "<video muted preload=\"auto\" width=\"" + std::to_string(s.frameWidth) +
            "\" height=\"" + std::to_string(s.frameHeight) + "\" src=\"" +
            (frames / "flow.mp4").string() + "#t=" + std::to_string(time) + "\"" +
            at(left, s.sheetHeight + s.frameHeight) + "></video>\n";
  }
  const fs::path folder =
      fs::temp_directory_path() / ("granudamp-fig6-shot-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "page.html") << page << "</body></html>\n";
  const int width = std::max(s.sheetWidth, 2 * s.frameWidth);
  const int height = s.sheetHeight + 2 * s.frameHeight;
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=" +
      std::to_string(width) + "," + std::to_string(height) +
      " --virtual-time-budget=5000 --screenshot=" + (folder / "shot.png").string() + " file://" +
      (folder / "page.html").string() + " >/dev/null 2>&1";
  if (std::system(command.c_str()) == 0) {
    s.image = granudamp::readPng((folder / "shot.png").string());
  }
  fs::remove_all(folder);
  shot = std::move(s);
  return *shot;
}

// How far a pixel is from the colour map: the map's value nearest it and the largest channel
// difference (0-255) there.
std::pair<float, int> nearestOnMap(const std::uint8_t* p) {
  static const std::vector<std::array<int, 3>> map = [] {
    std::vector<std::array<int, 3>> samples;
    for (int k = 0; k <= 255; ++k) {
      const std::array<float, 3> c = granudamp::colourMap(static_cast<float>(k) / 255.0f);
      samples.push_back({static_cast<int>(std::lround(255.0f * c[0])),
                         static_cast<int>(std::lround(255.0f * c[1])),
                         static_cast<int>(std::lround(255.0f * c[2]))});
    }
    return samples;
  }();
  std::size_t nearest = 0;
  int best = 1 << 30;
  for (std::size_t k = 0; k < map.size(); ++k) {
    const int worst = std::max(
        {std::abs(map[k][0] - p[0]), std::abs(map[k][1] - p[1]), std::abs(map[k][2] - p[2])});
    if (worst < best) {
      best = worst;
      nearest = k;
    }
  }
  return {static_cast<float>(nearest) / 255.0f, best};
}

// The colour bars within [x0, x1) x [y0, y1): groups of adjacent columns down which the colour
// map runs from its top to its bottom, unbroken (each pixel within 12 levels of the map, its
// value never rising by more than 0.02) over at least 30 pixels. Spheres lit in the map's
// colours do not: their shading leaves the map, and no column of them spans it in order.
std::vector<std::pair<int, int>> colourBars(const granudamp::Image& image, int x0, int y0, int x1,
                                            int y1) {
  std::vector<std::pair<int, int>> bars;  // first and last column
  for (int x = x0; x < x1; ++x) {
    bool found = false;
    int start = -1;
    float first = 0.0f, last = 0.0f;
    for (int y = y0; y <= y1 && !found; ++y) {
      const auto [value, distance] =
          y < y1 ? nearestOnMap(image.pixel(x, y)) : std::pair{0.0f, 255};
      const bool continues = distance <= 12 && start >= 0 && value <= last + 0.02f;
      if (continues) {
        last = value;
        continue;
      }
      found = start >= 0 && y - start >= 30 && first > 0.9f && last < 0.1f;
      start = distance <= 12 ? y : -1;
      first = last = value;
    }
    if (!found) continue;
    if (!bars.empty() && bars.back().second == x - 1) {
      bars.back().second = x;
    } else {
      bars.emplace_back(x, x);
    }
  }
  return bars;
}

// The shared screenshot is there, or what is missing: the fig6b folder or chromium's image.
::testing::AssertionResult haveFigure6Screenshot() {
  if (!fs::exists(fs::path(GRANUDAMP_REPRODUCTION_FIG6) / "fig6b" / "frames" / "frames.json")) {
    return ::testing::AssertionFailure() << "run the reproduce_fig6b_short test first";
  }
  if (figure6Screenshot().image.width <= 0) {
    return ::testing::AssertionFailure() << "chromium made no screenshot";
  }
  return ::testing::AssertionSuccess();
}

// The colour bar is the sheet's, once, where frames.json says; each frame has its own (the
// check finds a bar where there is one).
TEST_F(ReproduceVerb, Figure6SheetShowsOneColourBar) {
  REQUIRE_CHROMIUM();
  ASSERT_TRUE(haveFigure6Screenshot());
  const Figure6Screenshot& s = figure6Screenshot();
  const auto sheetBars = colourBars(s.image, 0, 0, s.sheetWidth, s.sheetHeight);
  ASSERT_EQ(sheetBars.size(), 1u) << "colour bars on the sheet";
  const std::vector<float> bar = s.frames["contact_sheet"]["colour_bar"].get<std::vector<float>>();
  EXPECT_GE(sheetBars[0].first, bar[0] - 1);
  EXPECT_LE(sheetBars[0].second, bar[2] + 1);
  EXPECT_GE(sheetBars[0].second - sheetBars[0].first, 0.5 * (bar[2] - bar[0]));
  const int framesBottom = s.sheetHeight + s.frameHeight;
  EXPECT_EQ(colourBars(s.image, 0, s.sheetHeight, 2 * s.frameWidth, framesBottom).size(), 2u)
      << "the two PNG frames' bars";
}

// Two frames, a half of the recording apart, as PNGs and as video frames: the cursor stands at
// each frame's time on the strip's time axis, the later one further right.
TEST_F(ReproduceVerb, Figure6CursorMovesWithTheFramesTime) {
  REQUIRE_CHROMIUM();
  ASSERT_TRUE(haveFigure6Screenshot());
  const Figure6Screenshot& s = figure6Screenshot();
  const nlohmann::json& trace = s.frames["trace"];
  const std::vector<float> plot = trace["plot"].get<std::vector<float>>();
  const double t0 = trace["time_range"][0], t1 = trace["time_range"][1];
  for (const bool video : {false, true}) {
    SCOPED_TRACE(video ? "video frames" : "PNG frames");
    const int top = s.sheetHeight + (video ? s.frameHeight : 0);
    std::array<double, 2> columns{};
    for (std::size_t i = 0; i < 2; ++i) {
      const double time = s.frames["frames"][s.shown[i]]["time"];
      const double expected = plot[0] + (time - t0) / (t1 - t0) * (plot[2] - plot[0]);
      columns[i] = granudamp::testing::cursorColumn(s.image, static_cast<int>(i) * s.frameWidth,
                                                    top, plot, video);
      EXPECT_NEAR(columns[i], expected, video ? 2.5 : 1.5)
          << "frame " << s.shown[i] << " at t = " << time;
    }
    EXPECT_GT(columns[1], columns[0] + 0.25 * (plot[2] - plot[0]));
  }
}

}  // namespace

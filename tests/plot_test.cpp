// The plots (report/plot): a plot from known data with its pixels where the data say, on
// linear and log axes, error bars with both caps showing however short, the key and the
// labels off the data, a bare resonance clipped and noted, a relative folder, a missing gnuplot.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "plot.hpp"
#include "plot_pixels.hpp"
#include "plot_script.hpp"
#include "png_io.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;
using granudamp_test::readPlotScript;

std::string scriptText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool dark(const Image& image, int column, int row) {
  const std::uint8_t* p = image.pixel(column, row);
  return p[0] < 90 && p[1] < 90 && p[2] < 90;
}

// Any dark pixel within `reach` of (column, row).
bool darkNear(const Image& image, Pixel at, int reach) {
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int c = static_cast<int>(std::lround(at.column)) + dx;
      const int r = static_cast<int>(std::lround(at.row)) + dy;
      if (c >= 0 && r >= 0 && c < image.width && r < image.height && dark(image, c, r)) return true;
    }
  }
  return false;
}

TEST(Plot, CurvePixelsSitWhereTheDataSay) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-plot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.title = "known data";
  spec.xLabel = "x [-]";
  spec.yLabel = "y [-]";
  PlotSeries s;
  s.label = "y = x^2";
  s.x = {1.0, 2.0, 3.0, 4.0};
  s.y = {1.0, 4.0, 9.0, 16.0};
  spec.series = {s};
  fitRanges(spec);
  // The end points half a cap and 4 pixels inside the axes.
  EXPECT_NEAR(plotPixel(spec, 1.0, 0.0).column - plotPixel(spec, spec.xMin, 0.0).column,
              kErrorBarCapPixels / 2.0 + 4.0, 1e-9);
  EXPECT_NEAR(plotPixel(spec, spec.xMax, 0.0).column - plotPixel(spec, 4.0, 0.0).column,
              kErrorBarCapPixels / 2.0 + 4.0, 1e-9);
  EXPECT_NEAR(spec.yMax, 17.6, 1e-12);
  renderPlot(spec, dir.string(), "known");
  ASSERT_TRUE(fs::exists(dir / "known.gp"));  // the script with its data stays beside
  const Image image = readPng((dir / "known.png").string());
  EXPECT_EQ(image.width, 960);
  EXPECT_EQ(image.height, 640);
  long darkPixels = 0;
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) darkPixels += dark(image, c, r);
  }
  EXPECT_GT(darkPixels, 2000);  // not blank: axes, text, the curve
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_TRUE(darkNear(image, plotPixel(spec, s.x[i], s.y[i]), 3)) << "point " << i;
  }
  // Inside the axes but far from the curve: background.
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 1.3, 14.0), 3));
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 3.8, 2.0), 3));
  fs::remove_all(dir);
}

// Log-log axes (the bench's plots): markers where the log transform puts them, background
// between them; a log axis that reaches zero is refused instead of drawn.
TEST(Plot, LogAxesPutPointsWhereTheDataSay) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-logplot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.xLabel = "t [s]";
  spec.yLabel = "error [%]";
  spec.xLog = spec.yLog = true;
  PlotSeries s;
  s.label = "rungs";
  s.pointsOnly = true;
  s.x = {2.0, 20.0, 200.0};
  s.y = {50.0, 5.0, 0.5};
  spec.series = {s};
  spec.xMin = 1.0;
  spec.xMax = 1000.0;
  spec.yMin = 0.1;
  spec.yMax = 100.0;
  // A decade is a third of each axis: 20 s sits 0.434 of the way along x, the axes spanning
  // 0.10 to 0.70 of the image's 960 pixels (gnuplot's 0 to 959).
  const Pixel middle = plotPixel(spec, 20.0, 5.0);
  EXPECT_NEAR(middle.column, (0.10 + std::log10(20.0) / 3.0 * 0.60) * 959, 1e-9);
  renderPlot(spec, dir.string(), "log");
  const Image image = readPng((dir / "log.png").string());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_TRUE(darkNear(image, plotPixel(spec, s.x[i], s.y[i]), 3)) << "point " << i;
  }
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 6.3, 15.8), 3));  // between markers
  spec.yMin = 0.0;
  EXPECT_THROW(renderPlot(spec, dir.string(), "zero"), PlotError);
  fs::remove_all(dir);
}

// Error bars on a line with markers (black) and on a scatter (red, larger markers): each has a
// bar taller than its marker and one of 6 pixels, shorter than the marker (9 to 12). The
// script draws every bar from the data's low to its high end, and the PNG has both caps of
// each where the axes put them, on both sides of the marker: the short bar's two caps apart,
// and the marker under a bar still filled.
TEST(Plot, ErrorBarsShowBothCapsEvenUnderTheMarker) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-bars-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.xLabel = "x [-]";
  spec.yLabel = "y [-]";
  spec.xMin = 0.0, spec.xMax = 4.0, spec.yMin = 0.0, spec.yMax = 10.0;
  const double half = 3.0 * 10.0 / (0.76 * 639.0);  // 3 pixels of y
  PlotSeries line;
  line.label = "line with markers";
  line.style = 0;
  line.x = {1.0, 2.0, 3.0};
  line.y = {2.0, 5.0, 3.0};
  line.yLow = {1.0, 5.0 - half, 2.5};
  line.yHigh = {3.0, 5.0 + half, 3.5};
  PlotSeries scatter;
  scatter.label = "scatter";
  scatter.style = 1;
  scatter.pointsOnly = true;
  scatter.x = {1.5, 2.5, 3.5};
  scatter.y = {7.0, 8.0, 7.0};
  scatter.yLow = {6.0, 8.0 - half, 6.5};
  scatter.yHigh = {8.0, 8.0 + half, 7.2};
  spec.series = {line, scatter};
  renderPlot(spec, dir.string(), "bars");
  const granudamp_test::PlotScript script = readPlotScript(scriptText(dir / "bars.gp"));
  const Image image = readPng((dir / "bars.png").string());
  for (const PlotSeries& s : spec.series) {
    const granudamp_test::ScriptSeries* drawn = script.titled(s.label);
    ASSERT_NE(drawn, nullptr) << s.label;
    granudamp_test::expectBars(*drawn, s.x, s.yLow, s.yHigh, s.label);
    granudamp_test::expectCapsDrawn(image, script, *drawn, s.label);
    // The short bar's marker: filled beside its bar.
    const Pixel point = plotPixel(spec, s.x[1], s.y[1]);
    const int column = static_cast<int>(std::lround(point.column));
    const int row = static_cast<int>(std::lround(point.row));
    EXPECT_TRUE(granudamp_test::shows(image, column + 2, row, drawn->colour)) << s.label;
  }
  // The scatter's short bar: two caps, not one smear (its point's row is clear beside it).
  const Pixel point = plotPixel(spec, scatter.x[1], scatter.y[1]);
  for (const int dc : {-9, -8, -7, 7, 8, 9}) {
    EXPECT_FALSE(granudamp_test::shows(image, static_cast<int>(std::lround(point.column)) + dc,
                                       static_cast<int>(std::lround(point.row)), "#d62728"))
        << dc;
  }
  fs::remove_all(dir);
}

// The key right of the axes and the labels inside them: drawn with its key entries (long
// ones wrapped) and labels, without the labels, and with neither, a plot whose points reach
// every corner of the axes differs only right of the axes where the key is (nothing of it
// runs off the image) and only inside the axes where the labels are (one by a point at the
// right edge).
TEST(Plot, KeyAndLabelsKeepOffTheData) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-key-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.title = "key and labels";
  spec.xLabel = "x [-]";
  spec.yLabel = "y [-]";
  const std::vector<std::string> titles = {
      "no damper", "lambda = 0.092 (predicted)",
      "a label far too long for one line of the key, wrapped between its words",
      "WWW MMM WWW MMM WWW MMM"};
  for (std::size_t k = 0; k < titles.size(); ++k) {
    PlotSeries s;
    s.label = titles[k];
    s.x = {0.0, 1.0, 2.0};
    s.y = k % 2 ? std::vector<double>{0.0, 1.0, 2.0} : std::vector<double>{2.0, 1.0, 0.0};
    s.yLow = {s.y[0] - 0.1, s.y[1] - 0.1, s.y[2] - 0.1};
    s.yHigh = {s.y[0] + 0.1, s.y[1] + 0.1, s.y[2] + 0.1};
    spec.series.push_back(s);
  }
  spec.labels = {{2.0, 2.0, "at the right edge"}, {0.0, 0.0, "at the left edge"}};
  fitRanges(spec);
  renderPlot(spec, dir.string(), "full");
  const std::string gp = scriptText(dir / "full.gp");
  EXPECT_NE(gp.find("keyentry"), std::string::npos);  // the long entry wrapped
  const granudamp_test::PlotScript script = readPlotScript(gp);
  for (const std::string& title : titles) EXPECT_NE(script.titled(title), nullptr) << title;
  PlotSpec unlabelled = spec;
  unlabelled.labels.clear();
  renderPlot(unlabelled, dir.string(), "unlabelled");
  PlotSpec bare = unlabelled;
  for (PlotSeries& s : bare.series) s.label.clear();
  renderPlot(bare, dir.string(), "bare");
  const Image full = readPng((dir / "full.png").string());
  const Image keyOnly = readPng((dir / "unlabelled.png").string());
  const Image neither = readPng((dir / "bare.png").string());
  const Pixel corner = plotPixel(spec, spec.xMin, spec.yMax);  // top left
  const Pixel far = plotPixel(spec, spec.xMax, spec.yMin);     // bottom right
  long keyPixels = 0, labelPixels = 0;
  for (int r = 0; r < full.height; ++r) {
    for (int c = 0; c < full.width; ++c) {
      const auto differ = [&](const Image& a, const Image& b) {
        return std::memcmp(a.pixel(c, r), b.pixel(c, r), 3) != 0;
      };
      if (differ(keyOnly, neither)) {
        ++keyPixels;
        ASSERT_GT(c, far.column + 2) << "the key drawn over the axes at " << c << ", " << r;
        ASSERT_LT(c, full.width - 2) << "the key runs off the image at row " << r;
      }
      if (differ(full, keyOnly)) {
        ++labelPixels;
        ASSERT_TRUE(c > corner.column && c < far.column && r > corner.row && r < far.row)
            << "a label drawn outside the axes at " << c << ", " << r;
      }
    }
  }
  EXPECT_GT(keyPixels, 1000);
  EXPECT_GT(labelPixels, 200);
  fs::remove_all(dir);
}

// A bare resonance far above the damped curves: the y axis stops at 2.5 times the damped
// maximum (with its 10% headroom), the title says where the bare curve peaks, and gnuplot
// clips the bare curve at the top of the axes instead of drawing it up the page.
TEST(Plot, BareCurveOffScaleIsClippedAndNoted) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-clip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.title = "clipped";
  spec.xLabel = "f [Hz]";
  spec.yLabel = "x rms [mm]";
  PlotSeries bare;  // first: drawn black, so dark() sees it
  bare.label = "without damper";
  bare.bare = true;
  bare.x = {1.0, 1.1, 1.2, 4.0};
  bare.y = {1.0, 20.0, 1.0, 1.0};
  PlotSeries damped;
  damped.label = "with damper";
  damped.x = {1.0, 2.0, 3.0, 4.0};
  damped.y = {1.0, 2.0, 1.5, 1.0};
  spec.series = {bare, damped};
  fitRanges(spec);
  EXPECT_NEAR(spec.yMax, 1.1 * 2.5 * 2.0, 1e-12);
  EXPECT_EQ(spec.note, "off scale: without damper the response peaks at 20 mm");
  renderPlot(spec, dir.string(), "clipped");
  std::ifstream script(dir / "clipped.gp");
  const std::string gp((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  EXPECT_NE(gp.find("(off scale: without damper the response peaks at 20 mm)"), std::string::npos);
  const Image image = readPng((dir / "clipped.png").string());
  // The falling flank inside the axes is drawn ...
  EXPECT_TRUE(darkNear(image, plotPixel(spec, 1.2 - 0.1 * 2.0 / 19.0, 3.0), 3));
  // ... and nothing above the axes in the spike's column (left of the centred title).
  const Pixel top = plotPixel(spec, 1.1, spec.yMax);
  const int column = static_cast<int>(std::lround(top.column));
  for (int r = 0; r < static_cast<int>(top.row) - 4; ++r) {
    for (int c = column - 6; c <= column + 6; ++c) {
      ASSERT_FALSE(dark(image, c, r)) << "drawn above the axes at column " << c << ", row " << r;
    }
  }
  // Without a bare series nothing is clipped or noted.
  spec.series = {damped};
  spec.note.clear();
  fitRanges(spec);
  EXPECT_NEAR(spec.yMax, 1.1 * 2.0, 1e-12);
  EXPECT_TRUE(spec.note.empty());
  fs::remove_all(dir);
}

TEST(Plot, RelativeFolderWorks) {
  const std::string dir = "granudamp-plot-relative-" + std::to_string(::getpid());
  fs::create_directories(dir);
  PlotSpec spec;
  PlotSeries line;
  line.label = "a line";
  line.x = line.y = {0.0, 1.0};
  spec.series = {line};
  fitRanges(spec);
  renderPlot(spec, dir, "relative");
  EXPECT_EQ(readPng((fs::path(dir) / "relative.png").string()).width, 960);
  fs::remove_all(dir);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  PlotSpec spec;
  try {
    renderPlot(spec, fs::temp_directory_path().string(), "granudamp-no-gnuplot");
    ADD_FAILURE() << "no error";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
  }
  setenv("PATH", path.c_str(), 1);
  fs::remove(fs::temp_directory_path() / "granudamp-no-gnuplot.gp");
}

}  // namespace
}  // namespace granudamp

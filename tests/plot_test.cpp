// The plots (report/plot): a plot from known data with its pixels where the data say, on
// linear and log axes, a bare resonance clipped and noted, a relative folder, a missing gnuplot.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "plot.hpp"
#include "png_io.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;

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
  EXPECT_EQ(spec.xMin, 1.0);
  EXPECT_EQ(spec.xMax, 4.0);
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
  // A decade is a third of each axis: 20 s sits 0.433 of the way along x.
  const Pixel middle = plotPixel(spec, 20.0, 5.0);
  EXPECT_NEAR(middle.column, (0.10 + std::log10(20.0) / 3.0 * 0.64) * 960, 1e-9);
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

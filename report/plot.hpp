#pragma once
// Response curves as PNG through gnuplot (pngcairo), run as a child process. Each plot is a
// self-contained script with its data inline (STEM.gp beside STEM.png), so a user can restyle
// a figure by editing the script and running `gnuplot STEM.gp`. Margins and ranges are fixed
// in the script, so a data point's pixel follows from plotPixel().
//
// What a reader can trust at a glance: the key stands right of the axes, in a margin nothing
// else is drawn in (long entries wrapped to fit it), and a label next to a point stays inside
// the axes; every point with an interval has its error bar, drawn over its marker with caps
// wider than any marker, so that a bar shorter than the marker still shows both ends.
#include <stdexcept>
#include <string>
#include <vector>

namespace granudamp {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The styles a series can take (PlotSeries::style): each a colour, a marker and a dash pattern.
constexpr int kPlotStyles = 8;

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;      // in plot units (e.g. Hz, mm); NaN: no value (failed point)
  std::vector<bool> converged;   // empty: all; false points get an open ring
  bool lineOnly = false;         // a closed-form curve: a thin line, no markers
  bool pointsOnly = false;       // a scatter: markers, no line
  bool dashed = false;           // with lineOnly: a dashed line (a level, not a curve)
  bool bare = false;             // the system without damper: may run off the top
  bool peakMarker = false;       // a curve's refined peak: a large open diamond, markers only
  std::vector<double> yLow, yHigh;  // empty: none; else each point's interval (error bars)
  // The colour and marker: an index of the style table (0 is black, which the studies' plots
  // give the system without damper), so that one curve reads the same in every view and
  // figure of it (a prediction's line and the simulation's points; a label across a page's
  // figures); -1: the series' own index. A lineOnly series with a style takes its colour
  // instead of the closed form's grey.
  int style = -1;
};

struct PlotLabel {  // text next to a data point
  double x, y;
  std::string text;
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  std::vector<PlotLabel> labels;
  double xMin = 0.0, xMax = 1.0, yMin = 0.0, yMax = 1.0;  // the axes' ranges
  bool xLog = false, yLog = false;                       // logarithmic axes
  int width = 960, height = 640;                         // pixels
  std::string note;  // a line under the title (e.g. what is off scale)
};

// The width of an error bar's caps in pixels (the widest marker is 12).
constexpr double kErrorBarCapPixels = 20.0;

// Axis ranges from the data: x over the data with room for the end points' caps inside the
// axes, y from 0 (or 10% below the lowest value or bar end, where one is negative) to the
// largest value (error bars included) with 10% headroom, but at most `clipFactor` times the
// largest value of the damped series when a bare one rises far above them (its resonance
// would flatten everything else).
void fitRanges(PlotSpec& spec, double clipFactor = 2.5);

// The gnuplot script that draws `spec` into `pngName` (relative to the script's folder).
std::string gnuplotScript(const PlotSpec& spec, const std::string& pngName);

// Writes DIR/STEM.gp and runs gnuplot in DIR to make DIR/STEM.png. Throws PlotError when
// gnuplot is missing or fails (its messages included).
void renderPlot(const PlotSpec& spec, const std::string& dir, const std::string& stem);

// The pixel (column, row from the top; the centre of pixel k is k) of a data point in the PNG
// of `spec`: gnuplot maps a screen fraction f to f (N - 1) of an image N pixels across.
struct Pixel {
  double column, row;
};
Pixel plotPixel(const PlotSpec& spec, double x, double y);

}  // namespace granudamp

#include "plot.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

#include "child_process.hpp"
#include "file_io.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// The plot area in screen fractions (gnuplot's "at screen"): fixed, so pixels are known. The
// right 30% is the key's: at 12 pt an entry of 20-odd characters fits on one line.
constexpr double kLeft = 0.10, kRight = 0.70, kBottom = 0.12, kTop = 0.88;
// The key's top left corner (screen fraction), clear of the end points' caps and the tick
// labels, and how far right of it its text starts (pixels: samplen 2 and the gap, measured).
constexpr double kKeyLeft = kRight + 0.015;
constexpr double kKeyTextPixels = 48.0;

// Distinct in grey too: colour, marker and dash differ from curve to curve.
const char* const kColours[kPlotStyles] = {"#000000", "#d62728", "#1f77b4", "#2ca02c",
                                "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
// Filled circle, triangle, square, ...
const int kPointTypes[kPlotStyles] = {7, 9, 5, 13, 11, 15, 3, 2};
const int kDashTypes[kPlotStyles] = {1, 2, 4, 5, 3, 1, 2, 4};

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string number(double v) { return formatValue(v, 10); }

// The plot area's width in pixels.
double areaPixels(const PlotSpec& spec) { return (kRight - kLeft) * (spec.width - 1); }

}  // namespace

void fitRanges(PlotSpec& spec, double clipFactor) {
  double xMin = INFINITY, xMax = -INFINITY, damped = 0.0, all = 0.0, lowest = 0.0;
  for (const PlotSeries& s : spec.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      const double top =
          s.yHigh.empty() || !std::isfinite(s.yHigh[i]) ? s.y[i] : std::max(s.y[i], s.yHigh[i]);
      const double bottom =
          s.yLow.empty() || !std::isfinite(s.yLow[i]) ? s.y[i] : std::min(s.y[i], s.yLow[i]);
      xMin = std::min(xMin, s.x[i]);
      xMax = std::max(xMax, s.x[i]);
      all = std::max(all, top);
      lowest = std::min(lowest, bottom);
      if (!s.bare) damped = std::max(damped, top);
    }
  }
  if (!(xMax > xMin)) {  // one x or none: a unit range around it
    xMin = std::isfinite(xMin) ? xMin - 0.5 : 0.0;
    xMax = xMin + 1.0;
  }
  // The end points half a cap and 4 pixels inside the axes: a cap on the border would be cut.
  const double pad = (kErrorBarCapPixels / 2.0 + 4.0) / areaPixels(spec);
  const double widen = pad / (1.0 - 2.0 * pad);  // of the data's range, each side
  if (spec.xLog) {
    const double factor = std::pow(xMax / xMin, widen);
    spec.xMin = xMin / factor;
    spec.xMax = xMax * factor;
  } else {
    spec.xMin = xMin - widen * (xMax - xMin);
    spec.xMax = xMax + widen * (xMax - xMin);
  }
  spec.yMin = 1.1 * lowest;
  const double top = damped > 0.0 && all > clipFactor * damped ? clipFactor * damped : all;
  spec.yMax = top > 0.0 ? 1.1 * top : 1.0;
  if (all > spec.yMax) {
    // The unit is the y label's, in brackets.
    const std::size_t open = spec.yLabel.rfind('['), close = spec.yLabel.rfind(']');
    spec.note = "off scale: without damper the response peaks at " +
                number(std::round(all * 10.0) / 10.0);
    if (open != std::string::npos && close > open) {
      spec.note.append(" ").append(spec.yLabel, open + 1, close - open - 1);
    }
  }
}

namespace {
double axisFraction(double v, double lo, double hi, bool logarithmic) {
  return logarithmic ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
}
}  // namespace

Pixel plotPixel(const PlotSpec& spec, double x, double y) {
  const double fx = axisFraction(x, spec.xMin, spec.xMax, spec.xLog);
  const double fy = axisFraction(y, spec.yMin, spec.yMax, spec.yLog);
  return {(kLeft + fx * (kRight - kLeft)) * (spec.width - 1),
          (1.0 - (kBottom + fy * (kTop - kBottom))) * (spec.height - 1)};
}

namespace {

// Terminal, margins, title, axis labels and ranges.
void writeFrame(std::ostream& gp, const PlotSpec& spec, const std::string& pngName) {
  gp << "# Written by granudamp; edit and run `gnuplot " << pngName.substr(0, pngName.rfind('.'))
     << ".gp` to restyle. The data are inline below.\n";
  gp << "set terminal pngcairo size " << spec.width << "," << spec.height
     << " enhanced font \"DejaVu Sans,12\" linewidth 1.5\n";
  gp << "set output " << quoted(pngName) << "\n";
  gp << "set encoding utf8\n";
  gp << "set lmargin at screen " << kLeft << "\nset rmargin at screen " << kRight
     << "\nset bmargin at screen " << kBottom << "\nset tmargin at screen " << kTop << "\n";
  gp << "set title " << quoted(spec.title + (spec.note.empty() ? "" : "\n(" + spec.note + ")"))
     << " noenhanced\n";
  gp << "set xlabel " << quoted(spec.xLabel) << " noenhanced\nset ylabel "
     << quoted(spec.yLabel) << (spec.yLog ? " offset 1.5,0" : "")  // log tick labels are wider
     << " noenhanced\n";
  gp << "set xrange [" << number(spec.xMin) << ":" << number(spec.xMax) << "]\n";
  gp << "set yrange [" << number(spec.yMin) << ":" << number(spec.yMax) << "]\n";
}

// A log axis gets ticks at 1, 2 and 5 of each decade: one label a decade is too few.
void writeLogTics(std::ostream& gp, const char* axis, double lo, double hi) {
  if (!(lo > 0.0 && hi > lo)) {
    throw PlotError(std::string("a logarithmic ") + axis + " axis needs 0 < min < max");
  }
  gp << "set logscale " << axis << "\nset " << axis << "tics (";
  const char* separator = "";
  for (double decade = std::pow(10.0, std::floor(std::log10(lo))); decade <= hi; decade *= 10.0) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m * decade < lo || m * decade > hi) continue;
      gp << separator << number(m * decade);
      separator = ", ";
    }
  }
  gp << ")\n";
}

// The x ends of a cap centred on x, kErrorBarCapPixels wide on the axis as drawn.
std::pair<double, double> capEnds(const PlotSpec& spec, double x) {
  const double half = kErrorBarCapPixels / 2.0 / areaPixels(spec);
  if (spec.xLog) {
    const double factor = std::pow(spec.xMax / spec.xMin, half);
    return {x / factor, x * factor};
  }
  return {x - half * (spec.xMax - spec.xMin), x + half * (spec.xMax - spec.xMin)};
}

// Each series as an inline data block $curveK: x, y, 1 if precise, the interval's low and
// high ends, the caps' left and right ends (NaN where there is no interval); returns whether
// any point is not precise.
bool writeDataBlocks(std::ostream& gp, const PlotSpec& spec) {
  bool anyUnsteady = false;
  const auto value = [](double v) { return std::isfinite(v) ? number(v) : "NaN"; };
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    gp << "$curve" << k << " << EOD\n";
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool steady = s.converged.empty() || s.converged[i];
      anyUnsteady = anyUnsteady || !steady;
      const auto [left, right] = capEnds(spec, s.x[i]);
      const bool bar = !s.yLow.empty();
      gp << number(s.x[i]) << " " << value(s.y[i]) << " " << (steady ? 1 : 0) << " "
         << value(bar ? s.yLow[i] : NAN) << " " << value(bar ? s.yHigh[i] : NAN) << " "
         << value(bar ? left : NAN) << " " << value(bar ? right : NAN) << "\n";
    }
    gp << "EOD\n";
  }
  return anyUnsteady;
}

// The text's width in pixels at the plots' 12 pt DejaVu Sans: each character's advance as
// pngcairo draws it (whole pixels, measured), 16 for one not measured (any byte beyond ASCII).
double textPixels(const std::string& text) {
  static const std::pair<std::string_view, int> kAdvances[] = {
      {"ijl", 4},        {" .,:;|/I'J", 5},  {"tfr()[]-!", 6},  {"s_", 8},
      {"cxvykzFLT", 9},  {"EKPSY", 10},      {"ABCRVXZ", 11},   {"DGHNU&", 12},
      {"OQw=+^<>~", 13}, {"M", 14},          {"%", 15},         {"mW", 16}};
  double width = 0.0;
  for (const char c : text) {
    int advance = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ? 10 : 16;
    for (const auto& [characters, pixels] : kAdvances) {
      if (characters.find(c) != std::string_view::npos) advance = pixels;
    }
    width += advance;
  }
  return width;
}

// A key entry's text in lines of at most `pixels`, broken between words (a longer word keeps a
// line of its own); none for an empty label.
std::vector<std::string> keyLines(const std::string& label, double pixels) {
  std::vector<std::string> lines;
  std::istringstream words(label);
  for (std::string word; words >> word;) {
    if (!lines.empty() && textPixels(lines.back() + " " + word) <= pixels) {
      lines.back() += " " + word;
    } else {
      lines.push_back(word);
    }
  }
  return lines;
}

// The plot command: per series its clause, its error bars (the bar, then the low and the
// high cap, as vectors over the marker) and its key's further lines; then open rings around
// the points that did not reach the precision asked for.
void writePlotCommand(std::ostream& gp, const PlotSpec& spec, bool anyUnsteady) {
  const double keyWidth =
      (1.0 - kKeyLeft) * (spec.width - 1) - kKeyTextPixels - 2.0;  // 2 pixels from the edge
  std::vector<std::string> clauses;
  // A clause drawn with `title`'s lines in the key.
  const auto titled = [&](const std::string& clause, const std::string& title) {
    const std::vector<std::string> lines = keyLines(title, keyWidth);
    const std::size_t split = clause.find(" with ");
    clauses.push_back(clause.substr(0, split) +
                      (lines.empty() ? " notitle" : " title " + quoted(lines.front())) +
                      clause.substr(split));
    // Indented: read as the entry above continued.
    for (std::size_t i = 1; i < lines.size(); ++i) {
      clauses.push_back("keyentry with lines lc bgnd title " + quoted("  " + lines[i]));
    }
  };
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    const std::size_t style = (s.style >= 0 ? static_cast<std::size_t>(s.style) : k) % kPlotStyles;
    const std::string data = "$curve" + std::to_string(k);
    const std::string colour = std::string(" lc rgb \"") +
                               (s.lineOnly && s.style < 0 ? "#777777" : kColours[style]) + "\"";
    std::ostringstream clause;
    clause << data << " using 1:2";
    if (s.lineOnly) {
      clause << " with lines lw " << (s.style >= 0 ? 1.5 : 1.0) << colour << " dt "
             << (s.dashed ? 2 : 1);
    } else if (s.peakMarker) {
      clause << " with points" << colour << " pt 12 ps 2.4 lw 2";
    } else if (s.pointsOnly) {
      clause << " with points" << colour << " pt " << kPointTypes[style] << " ps 1.3";
    } else {
      clause << " with linespoints" << colour << " pt " << kPointTypes[style] << " ps 1.1 dt "
             << kDashTypes[style];
    }
    titled(clause.str(), s.label);
    if (!s.yLow.empty()) {
      for (const char* ends : {"1:4:(0):($5-$4)", "6:4:($7-$6):(0)", "6:5:($7-$6):(0)"}) {
        clauses.push_back(data + " using " + ends + " notitle with vectors nohead" + colour);
      }
    }
  }
  if (anyUnsteady) {
    bool first = true;
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const std::vector<bool>& steady = spec.series[k].converged;
      if (std::find(steady.begin(), steady.end(), false) == steady.end()) continue;
      titled("$curve" + std::to_string(k) +
                 " using 1:($3 == 0 ? $2 : NaN) with points pt 6 ps 2.2 lc rgb \"#000000\"",
             first ? "not precise by max_time" : "");
      first = false;
    }
  }
  gp << "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) gp << (i ? ", \\\n     " : "") << clauses[i];
  gp << "\n";
}

// Labels beside their points, on the side toward the middle of the axes: text that runs from
// a point near the right edge would cross into the key.
void writeLabels(std::ostream& gp, const PlotSpec& spec) {
  for (const PlotLabel& l : spec.labels) {
    const bool leftOfPoint = axisFraction(l.x, spec.xMin, spec.xMax, spec.xLog) > 0.5;
    gp << "set label " << quoted(l.text) << " at " << number(l.x) << "," << number(l.y)
       << (leftOfPoint ? " right offset -0.8,0.8" : " left offset 0.8,0.8")
       << " noenhanced front\n";
  }
}

}  // namespace

std::string gnuplotScript(const PlotSpec& spec, const std::string& pngName) {
  std::ostringstream gp;
  writeFrame(gp, spec, pngName);
  if (spec.xLog) writeLogTics(gp, "x", spec.xMin, spec.xMax);
  if (spec.yLog) writeLogTics(gp, "y", spec.yMin, spec.yMax);
  writeLabels(gp, spec);
  gp << "set grid lc rgb \"#dddddd\"\nset border lw 1\nset tics out nomirror\n";
  // Right of the axes, where nothing else is drawn.
  gp << "set key at screen " << kKeyLeft << "," << kTop
     << " left top vertical Left reverse noenhanced samplen 2 spacing 1.3\n";
  gp << "set datafile missing \"NaN\"\n";
  writePlotCommand(gp, spec, writeDataBlocks(gp, spec));
  return gp.str();
}

void renderPlot(const PlotSpec& spec, const std::string& dir, const std::string& stem) {
  namespace fs = std::filesystem;
  const std::string script = (fs::path(dir) / (stem + ".gp")).string();
  writeFileAtomically(script, gnuplotScript(spec, stem + ".png"));
  // Absolute: the child changes into dir before it opens the log.
  const std::string log = fs::absolute(fs::path(dir) / (stem + ".gnuplot.log")).string();

  int status = 0;
  std::string messages;
  try {
    ChildProcess gnuplot("gnuplot", {stem + ".gp"}, log, dir);
    status = gnuplot.finish();
    messages = gnuplot.log();
  } catch (const SpawnError& e) {
    throw PlotError(e.error == ENOENT
                        ? "gnuplot not found: install gnuplot-nox (scripts/install-deps.sh)"
                        : e.what());
  }
  std::error_code ignored;
  if (status != 0) {
    throw PlotError(script + ": gnuplot " +
                    (status > 0 ? "exited with status " + std::to_string(status)
                                : std::string("was killed")) +
                    (messages.empty() ? "" : ": " + messages));
  }
  fs::remove(log, ignored);
  // gnuplot says nothing when the disk (or a file-size limit) cuts its PNG short: a whole
  // PNG ends with its IEND chunk.
  const fs::path png = fs::path(dir) / (stem + ".png");
  std::ifstream in(png, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  std::string end(8, '\0');
  if (size >= 8) {
    in.seekg(size - 8);
    in.read(end.data(), 8);
  }
  if (size < 8 || end != std::string("IEND\xAE\x42\x60\x82", 8)) {
    fs::remove(png, ignored);
    throw PlotError(png.string() + ": gnuplot left it incomplete (is the disk full?)");
  }
}

}  // namespace granudamp

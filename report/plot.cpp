#include "plot.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "file_io.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// The plot area in screen fractions (gnuplot's "at screen"): fixed, so pixels are known.
constexpr double kLeft = 0.10, kRight = 0.74, kBottom = 0.12, kTop = 0.88;

// Distinct in grey too: colour, marker and dash differ from curve to curve.
const char* const kColours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c",
                                "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
const int kPointTypes[] = {7, 9, 5, 13, 11, 15, 3, 2};  // filled circle, triangle, square, ...
const int kDashTypes[] = {1, 2, 4, 5, 3, 1, 2, 4};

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

}  // namespace

void fitRanges(PlotSpec& spec, double clipFactor) {
  double xMin = INFINITY, xMax = -INFINITY, damped = 0.0, all = 0.0;
  for (const PlotSeries& s : spec.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      const double top =
          s.yHigh.empty() || !std::isfinite(s.yHigh[i]) ? s.y[i] : std::max(s.y[i], s.yHigh[i]);
      xMin = std::min(xMin, s.x[i]);
      xMax = std::max(xMax, s.x[i]);
      all = std::max(all, top);
      if (!s.bare) damped = std::max(damped, top);
    }
  }
  if (!(xMax > xMin)) {  // one x or none: a unit range around it
    xMin = std::isfinite(xMin) ? xMin - 0.5 : 0.0;
    xMax = xMin + 1.0;
  }
  spec.xMin = xMin;
  spec.xMax = xMax;
  spec.yMin = 0.0;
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
  return {(kLeft + fx * (kRight - kLeft)) * spec.width,
          (1.0 - (kBottom + fy * (kTop - kBottom))) * spec.height};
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

// Each series as an inline data block $curveK (x, y, 1 if precise, interval low and high);
// returns whether any point is not precise.
bool writeDataBlocks(std::ostream& gp, const PlotSpec& spec) {
  bool anyUnsteady = false;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    gp << "$curve" << k << " << EOD\n";
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool steady = s.converged.empty() || s.converged[i];
      anyUnsteady = anyUnsteady || !steady;
      const auto value = [](double v) { return std::isfinite(v) ? number(v) : "NaN"; };
      gp << number(s.x[i]) << " " << value(s.y[i]) << " " << (steady ? 1 : 0) << " "
         << value(s.yLow.empty() ? NAN : s.yLow[i]) << " "
         << value(s.yHigh.empty() ? NAN : s.yHigh[i]) << "\n";
    }
    gp << "EOD\n";
  }
  return anyUnsteady;
}

// The plot command: one clause per series, its error bars, then open rings around the
// points that did not reach the precision asked for.
void writePlotCommand(std::ostream& gp, const PlotSpec& spec, bool anyUnsteady) {
  gp << "plot ";
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    const std::size_t style = (s.style >= 0 ? static_cast<std::size_t>(s.style) : k) % 8;
    if (k > 0) gp << ", \\\n     ";
    gp << "$curve" << k << " using 1:2 " << (s.label.empty() ? "notitle" : "title " + quoted(s.label));
    if (s.lineOnly) {
      gp << " with lines lw " << (s.style >= 0 ? 1.5 : 1.0) << " lc rgb \""
         << (s.style >= 0 ? kColours[style] : "#777777") << "\" dt " << (s.dashed ? 2 : 1);
    } else if (s.pointsOnly) {
      gp << " with points lc rgb \"" << kColours[style] << "\" pt " << kPointTypes[style]
         << " ps 1.3";
    } else {
      gp << " with linespoints lc rgb \"" << kColours[style] << "\" pt " << kPointTypes[style]
         << " ps 1.1 dt " << kDashTypes[style];
    }
    if (!s.yLow.empty()) {
      gp << ", \\\n     $curve" << k << " using 1:2:4:5 notitle with yerrorbars lc rgb \""
         << kColours[style] << "\" pt 7 ps 0";
    }
  }
  if (anyUnsteady) {
    bool titled = false;
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const std::vector<bool>& steady = spec.series[k].converged;
      if (std::find(steady.begin(), steady.end(), false) == steady.end()) continue;
      gp << ", \\\n     $curve" << k << " using 1:($3 == 0 ? $2 : NaN) "
         << (titled ? "notitle" : "title \"not precise by max_time\"")
         << " with points pt 6 ps 2.2 lc rgb \"#000000\"";
      titled = true;
    }
  }
  gp << "\n";
}

}  // namespace

std::string gnuplotScript(const PlotSpec& spec, const std::string& pngName) {
  std::ostringstream gp;
  writeFrame(gp, spec, pngName);
  if (spec.xLog) writeLogTics(gp, "x", spec.xMin, spec.xMax);
  if (spec.yLog) writeLogTics(gp, "y", spec.yMin, spec.yMax);
  for (const PlotLabel& l : spec.labels) {
    gp << "set label " << quoted(l.text) << " at " << number(l.x) << "," << number(l.y)
       << " offset 0.8,0.8 noenhanced front\n";
  }
  gp << "set grid lc rgb \"#dddddd\"\nset border lw 1\nset tics out nomirror\n";
  gp << "set key outside right top vertical Left reverse noenhanced samplen 3 spacing 1.3\n";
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

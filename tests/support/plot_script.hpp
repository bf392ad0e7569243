#pragma once
// A gnuplot script of report/plot read back as gnuplot is given it: the frame (size, ranges,
// log axes) and each series' data block with the clauses that draw it, so that a test checks
// what a plot draws against the data it was made from (expectBars: every error bar's ends).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace granudamp_test {

struct ScriptRow {  // a data block's row: x y steady low high capLeft capRight
  double x, y;
  bool steady;
  double low, high, capLeft, capRight;
};

struct ScriptSeries {
  std::string title;   // its key entry, the further lines joined by a space; empty: none
  std::string colour;  // lc rgb of its clause
  int pointType = 0;   // pt of its clause; 0: no marker
  // Its bar (column 4 to 5 at x) and both caps (6 to 7 at 4 and at 5) drawn as vectors, in
  // its colour.
  bool bars = false;
  std::vector<ScriptRow> rows;
};

struct PlotScript {
  int width = 0, height = 0;
  double xMin = NAN, xMax = NAN, yMin = NAN, yMax = NAN;
  bool xLog = false, yLog = false;
  std::vector<ScriptSeries> series;  // $curve0, $curve1, ...

  // The series whose key entry is `title`, or null.
  const ScriptSeries* titled(const std::string& title) const {
    for (const ScriptSeries& s : series) {
      if (s.title == title) return &s;
    }
    return nullptr;
  }
};

namespace plot_script_detail {

// The quoted string that starts at text[at] ('"'), unescaped.
inline std::string quotedAt(const std::string& text, std::size_t at) {
  std::string out;
  for (std::size_t i = at + 1; i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

// The word after `key` in a clause ("pt 7" -> "7"), or empty.
inline std::string after(const std::string& clause, const std::string& key) {
  const std::size_t at = clause.find(" " + key + " ");
  if (at == std::string::npos) return "";
  std::istringstream rest(clause.substr(at + key.size() + 2));
  std::string word;
  rest >> word;
  return word;
}

// The range [a:b] of a `set xrange` line.
inline void rangeOf(const std::string& line, double& lo, double& hi) {
  const std::size_t open = line.find('['), colon = line.find(':'), close = line.find(']');
  lo = std::stod(line.substr(open + 1, colon - open - 1));
  hi = std::stod(line.substr(colon + 1, close - colon - 1));
}

}  // namespace plot_script_detail

inline PlotScript readPlotScript(const std::string& text) {
  namespace d = plot_script_detail;
  PlotScript script;
  std::istringstream lines(text);
  ScriptSeries* block = nullptr;  // the data block being read
  ScriptSeries* lastTitled = nullptr;
  bool plotting = false;
  for (std::string line; std::getline(lines, line);) {
    if (block) {
      if (line == "EOD") {
        block = nullptr;
        continue;
      }
      std::istringstream row(line);
      std::string v[7];
      for (std::string& word : v) row >> word;
      block->rows.push_back({std::stod(v[0]), std::stod(v[1]), v[2] == "1", std::stod(v[3]),
                             std::stod(v[4]), std::stod(v[5]), std::stod(v[6])});
    } else if (line.rfind("set terminal pngcairo size ", 0) == 0) {
      std::sscanf(line.c_str(), "set terminal pngcairo size %d,%d", &script.width,
                  &script.height);
    } else if (line.rfind("set xrange ", 0) == 0) {
      d::rangeOf(line, script.xMin, script.xMax);
    } else if (line.rfind("set yrange ", 0) == 0) {
      d::rangeOf(line, script.yMin, script.yMax);
    } else if (line == "set logscale x") {
      script.xLog = true;
    } else if (line == "set logscale y") {
      script.yLog = true;
    } else if (line.rfind("$curve", 0) == 0 && line.find(" << EOD") != std::string::npos) {
      block = &script.series.emplace_back();
    } else if (line.rfind("plot ", 0) == 0 || plotting) {
      // One clause a line: "plot A, \", "     B, \", ..., "     Z".
      plotting = line.size() >= 3 && line.compare(line.size() - 3, 3, ", \\") == 0;
      const std::size_t start = line.rfind("plot ", 0) == 0 ? 5 : 0;
      std::string clause = line.substr(line.find_first_not_of(' ', start));
      if (plotting) clause.resize(clause.size() - 3);
      const std::size_t title = clause.find(" title \"");
      if (clause.rfind("keyentry ", 0) == 0) {
        std::string more = d::quotedAt(clause, title + 7);
        more.erase(0, more.find_first_not_of(' '));  // the indent of a further line
        if (lastTitled) lastTitled->title.append(" ").append(more);
        continue;
      }
      const std::size_t k = std::stoul(clause.substr(6));
      ScriptSeries& s = script.series.at(k);
      const std::string colour = d::quotedAt(clause, clause.find(" lc rgb \"") + 8);
      const std::string using_ = d::after(clause, "using");
      if (using_ == "1:2") {
        s.colour = colour;
        const std::string pt = d::after(clause, "pt");
        s.pointType = pt.empty() ? 0 : std::stoi(pt);
        if (title != std::string::npos) {
          s.title = d::quotedAt(clause, title + 7);
          lastTitled = &s;
        }
      } else if (title != std::string::npos) {
        lastTitled = nullptr;  // the rings' entry
      } else if (using_ == "1:4:(0):($5-$4)") {
        s.bars = colour == s.colour;
      } else if (using_ == "6:4:($7-$6):(0)" || using_ == "6:5:($7-$6):(0)") {
        s.bars = s.bars && colour == s.colour;
      }
    }
  }
  return script;
}

// `drawn` has its bar at each point: x and both ends the data's (to the script's 10 digits),
// or none (NaN) where the data have no interval. what: the plot and curve, for messages.
inline void expectBars(const ScriptSeries& drawn, const std::vector<double>& x,
                       const std::vector<double>& low, const std::vector<double>& high,
                       const std::string& what) {
  EXPECT_TRUE(drawn.bars) << what << ": no error bars drawn";
  ASSERT_EQ(drawn.rows.size(), x.size()) << what;
  const auto same = [](double drawnValue, double data) {
    return std::isnan(data) ? std::isnan(drawnValue)
                            : std::abs(drawnValue - data) <= 1e-9 * std::abs(data);
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const ScriptRow& r = drawn.rows[i];
    EXPECT_TRUE(same(r.x, x[i])) << what << ", point " << i << ": x " << r.x << ", data " << x[i];
    EXPECT_TRUE(same(r.low, low[i]))
        << what << ", point " << i << ": low end " << r.low << ", data " << low[i];
    EXPECT_TRUE(same(r.high, high[i]))
        << what << ", point " << i << ": high end " << r.high << ", data " << high[i];
    if (std::isnan(low[i])) continue;
    // The caps reach both sides of the point (their pixels: expectCapsDrawn).
    EXPECT_TRUE(r.capLeft < r.x && r.x < r.capRight) << what << ", point " << i;
  }
}

}  // namespace granudamp_test

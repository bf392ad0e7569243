#include "reproduction_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include "case_loader.hpp"
#include "file_io.hpp"
#include "html.hpp"
#include "interval.hpp"
#include "number_format.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<PaperFigure>& paperFigures() {
  static const std::vector<PaperFigure> figures = {
      {"fig3a", "Figure 3(a). Influence of the particle material on the frequency response of the "
                "primary system (a = 1.0 mm), lambda = 0.092: no damper, lead, SUS304, steel, "
                "acrylic resin.", true},
      {"fig3b", "Figure 3(b). Influence of the particle material on the frequency response of the "
                "primary system (a = 1.0 mm), lambda = 0.138: no damper, lead, SUS304, steel, "
                "acrylic resin.", true},
      {"fig5a", "Figure 5(a). Comparison between experimental and calculated results (L = 58 mm, "
                "W = H = 38 mm, r = 3.0 mm), a = 0.5 mm: no damper, lambda = 0.092, lambda = "
                "0.115.", true},
      {"fig5b", "Figure 5(b). Comparison between experimental and calculated results (L = 58 mm, "
                "W = H = 38 mm, r = 3.0 mm), a = 1.0 mm: no damper, lambda = 0.092, lambda = "
                "0.115.", true},
      {"fig6a", "Figure 6(a). Behavior of granular materials (a = 1.0 mm, f = 11.2 Hz): L = 78 mm, "
                "W = H = 38 mm, N = 200, r = 3.0 mm.", false},
      {"fig6b", "Figure 6(b). Behavior of granular materials (a = 1.0 mm, f = 11.2 Hz): L = 58 mm, "
                "W = H = 38 mm, N = 200, r = 3.0 mm.", false},
      {"fig6c", "Figure 6(c). Behavior of granular materials (a = 1.0 mm, f = 11.2 Hz): L = 78 mm, "
                "W = H = 38 mm, N = 20, r = 6.5 mm.", false},
      {"fig7", "Figure 7. Influence of the mass ratio on the damping efficiency (W = H = 38 mm, "
               "r = 3.0 mm, a = 1.0 mm): lambda = 0.092, 0.115, 0.138.", true},
      {"fig8", "Figure 8. Influence of the particle radius on the damping efficiency (W = H = "
               "38 mm, lambda = 0.092, a = 1.0 mm): r = 3.0, 5.0, 6.5 mm.", true},
      {"fig9a", "Figure 9(a). Influence of the cavity dimensions on the damping efficiency "
                "(lambda = 0.092, a = 1.0 mm): effect of the cavity height (W = 38 mm), H = 33, "
                "38, 48 mm.", true},
      {"fig9b", "Figure 9(b). Influence of the cavity dimensions on the damping efficiency "
                "(lambda = 0.092, a = 1.0 mm): effect of the cavity width (H = 38 mm), W = 33, "
                "38, 48 mm.", true},
  };
  return figures;
}

ReproductionData readReproduction(const std::string& dir) {
  ReproductionData data;
  for (const PaperFigure& f : paperFigures()) {
    const fs::path folder = fs::path(dir) / f.name;
    if (f.study) {
      if (fs::exists(folder / "report.json")) {
        data.studies[f.name] = readJsonFile((folder / "report.json").string());
      }
    } else if (fs::exists(folder / "trajectory.json")) {
      const Trajectory t = readTrajectory(folder.string(), false);
      if (!t.frames.empty()) data.floorContacts[f.name] = floorCount(t.frames, t.frequency, t.length);
    }
  }
  return data;
}

namespace {

std::string seconds(double s) { return formatValue(s, s < 100.0 ? 3 : 4) + " s"; }

std::string value(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The parameters a reader wants to see: the base case's main keys and what the study varies.
std::string studyParameters(const json& report) {
  const json& study = report.at("study");
  const json& base = study.at("base_case");
  std::ostringstream out;
  out << "<table class=\"parameters\">";
  const auto row = [&out](const std::string& key, const std::string& text) {
    out << "<tr><th>" << escaped(key) << "</th><td>" << escaped(text) << "</td></tr>";
  };
  row("fidelity", value(study.at("fidelity")));
  const json& x = study.at("x");
  const json& xs = x.at("values");
  row("x: " + value(x.at("key")), value(xs.front()) + " to " + value(xs.back()) + " (" +
                                      std::to_string(xs.size()) + " values)");
  if (study.contains("frequency")) {
    const json& f = study["frequency"];
    row("frequency search", value(f["values"].front()) + " to " + value(f["values"].back()) +
                                " Hz, " + std::to_string(f["values"].size()) +
                                " coarse points, refined to " + value(f["tolerance"]) + " Hz");
  }
  std::string curves;
  for (const json& c : study.at("curves")) {
    curves += (curves.empty() ? "" : "; ") + c["label"].get<std::string>() + " " + c["set"].dump();
  }
  row("curves", curves);
  for (const char* section : {"primary", "excitation", "cavity", "particles", "contact", "time"}) {
    if (base.contains(section)) row(section, base[section].dump());
  }
  row("steady state", study.at("steady_state").dump());
  out << "</table>";
  return out.str();
}

std::string runParameters(const json& result) {
  const json& c = result.at("case");
  std::ostringstream out;
  out << "<table class=\"parameters\">";
  for (const char* section : {"primary", "excitation", "cavity", "particles", "contact", "time"}) {
    if (c.contains(section)) {
      out << "<tr><th>" << section << "</th><td>" << escaped(c[section].dump()) << "</td></tr>";
    }
  }
  out << "</table>";
  return out.str();
}

// Table 1's contact stiffnesses (N/m^1.5): softer than acrylic's E and nu give, which the
// paper chose and the reproduction keeps.
constexpr double kTable1ParticleStiffness = 1.0e7, kTable1WallStiffness = 1.3e7;

// Whether a warning is the paper's own choice in a case (its `contact` section): the
// stiffness warning where the case keeps Table 1's stiffnesses.
bool paperChoice(const json& warning, const json& contact) {
  return warning["code"] == "stiffness_material" &&
         contact.value("stiffness_particle", json()) == kTable1ParticleStiffness &&
         contact.value("stiffness_wall", json()) == kTable1WallStiffness;
}

// Warnings as a paragraph (empty when none): a run's, each with its message, or a study's
// by code (countWarnings), with how many of its `points` have it and one point's message. A
// warning the paper's own parameters cause (paperChoice, of the base case's `contact`) is
// said once, as the paper's choice, without a count: it is the figure's, not its points'.
std::string warningsParagraph(const json& warnings, std::size_t points, const json& contact) {
  if (warnings.empty()) return "";
  std::ostringstream out;
  out << "<p class=\"warnings\">Warnings (docs/physics.md): ";
  for (std::size_t k = 0; k < warnings.size(); ++k) {
    const json& w = warnings[k];
    out << (k ? "; " : "") << "<b>" << escaped(w["code"].get<std::string>()) << "</b> ";
    if (paperChoice(w, contact)) {
      out << "(the paper's choice: Table 1's stiffnesses, 1.0e7 and 1.3e7 N/m^1.5, kept "
             "where the figure's curves keep them) ";
    } else if (w.contains("count")) {
      out << "on " << w["count"].get<int>() << " of " << points << " points, e.g. ";
    }
    out << escaped(w["message"].get<std::string>());
  }
  out << ".</p>";
  return out.str();
}

// The study's points' warnings by code, in order of first appearance: code, message (the
// first point's), count: the points that have the code (a point warning twice under one code,
// of the particles' stiffness and the walls', counts once).
json countWarnings(const json& points) {
  json byCode = json::array();
  for (const json& p : points) {
    std::vector<json> seen;
    for (const json& w : p.value("warnings", json::array())) {
      if (std::find(seen.begin(), seen.end(), w["code"]) != seen.end()) continue;
      seen.push_back(w["code"]);
      auto it = std::find_if(byCode.begin(), byCode.end(),
                             [&w](const json& e) { return e["code"] == w["code"]; });
      if (it == byCode.end()) {
        byCode.push_back({{"code", w["code"]}, {"message", w["message"]}, {"count", 0}});
        it = byCode.end() - 1;
      }
      (*it)["count"] = (*it)["count"].get<int>() + 1;
    }
  }
  return byCode;
}

// Records for tests whether every image decoded, whether the page is wider than the view, and
// whether its videos play.
const char* const kSelfCheck = R"(
window.addEventListener("load", function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++loaded;
  document.body.setAttribute("data-images-loaded", loaded + "/" + images.length);
  var wide = document.documentElement.scrollWidth > document.documentElement.clientWidth;
  document.body.setAttribute("data-overflow", wide ? "yes" : "no");
  // Videos that can play and whose time has advanced half a second, looked at every quarter
  // second until all do or 8 s have passed.
  var videos = document.querySelectorAll("video"), waited = 0;
  // Muted, so any browser may play them; some hold autoplay back until asked.
  for (var k = 0; k < videos.length; ++k) if (videos[k].paused) videos[k].play().catch(function () {});
  (function look() {
    var playing = 0;
    for (var i = 0; i < videos.length; ++i) {
      var v = videos[i];
      if (!v.error && v.readyState >= 2 && v.currentTime > 0.5) ++playing;
    }
    document.body.setAttribute("data-videos-playing", playing + "/" + videos.length);
    if (playing < videos.length && (waited += 250) < 8000) setTimeout(look, 250);
  })();
});
)";

// The levels of the studies' intervals (each its resolved steady_state.confidence; one that
// names none was made at the default) as the introduction names them: "95%", or "90% or 95%"
// where the studies asked for different ones.
std::string confidenceLevels(const ReproductionData& data) {
  std::set<double> levels;
  for (const auto& [name, report] : data.studies) {
    levels.insert(report.value("/study/steady_state/confidence"_json_pointer, kConfidence));
  }
  if (levels.empty()) levels.insert(kConfidence);
  std::string text;
  for (const double c : levels) text += (text.empty() ? "" : " or ") + confidenceLabel(c);
  return text;
}

// The page's head (style, self-check), its title and the introduction.
std::string pageOpening(const ReproductionData& data) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>granudamp: reproduction of Saeki (2002)</title>\n<style>" << kPageStyle
       << "</style>\n<script>" << kSelfCheck << "</script>\n</head>\n<body>\n";
  html << "<h1>Impact damping with granular materials: reproduction of Saeki (2002)</h1>\n";
  html << "<p>Made by granudamp. Each figure below is our simulation of the paper's; the "
          "findings the paper states are checked against our numbers at the end. Every "
          "point carries a " << confidenceLevels(data) << " confidence interval (error bars; "
          "docs/studies.md says how it is computed); a finding is PASS only where the "
          "intervals separate the way it says, FAIL where they contradict it, and UNDECIDED "
          "where they overlap, with the precision that would decide it.</p>\n";
  return html.str();
}

std::string findingsTable(const std::vector<ClaimCheck>& claims) {
  std::ostringstream html;
  html << "<h2>Findings</h2>\n<table class=\"claims\">\n";
  for (const ClaimCheck& c : claims) {
    const char* css = c.verdict == ClaimVerdict::NotRun ? "notrun" : verdictName(c.verdict);
    html << "<tr><th>" << c.number << ". " << escaped(c.statement) << " (Fig. " << c.figures
         << ")</th><td><span class=\"" << css << "\">" << verdictName(c.verdict) << "</span> "
         << escaped(c.evidence) << "</td></tr>\n";
  }
  html << "</table>\n";
  return html.str();
}

// A study's points in a paragraph: how many converged and how precise, its fidelity and
// times, links to its files, and its points' warnings.
std::string studySummary(const PaperFigure& f, const json& report) {
  double simulated = 0.0;
  int converged = 0, multistable = 0;
  std::vector<double> relative;
  const json points = report.value("points", json::array());
  const auto refining = std::count_if(points.begin(), points.end(), [](const json& p) {
    return p.value("role", "") == "refine";
  });
  for (const json& p : points) {
    simulated += p.value("wall_seconds", 0.0);
    converged += p.value("converged", false);
    multistable += p.value("multistable", false);
    if (p.contains("rms_ci_rel")) relative.push_back(p["rms_ci_rel"].get<double>());
  }
  std::sort(relative.begin(), relative.end());
  const json summary = report.value("summary", json::object());
  const json study = report.value("study", json::object());
  std::ostringstream html;
  html << "<p>" << points.size() << " points";
  if (refining > 0) html << " (" << refining << " of them refining the curves' peaks)";
  html << " (" << converged << " within +-"
       << formatValue(100.0 * study.value("steady_state", json::object()).value("precision", 0.0), 3)
       << "%, " << multistable << " multistable";
  if (!relative.empty()) {
    html << "; interval half-width median " << formatFixed(100.0 * relative[relative.size() / 2], 1)
         << "%, worst " << formatFixed(100.0 * relative.back(), 1) << "%";
  }
  html << "), fidelity <b>" << escaped(report.value("fidelity", "")) << "</b>; "
       << "simulation time of the points " << seconds(simulated)
       << ", wall time of the last invocation " << seconds(summary.value("wall_seconds", 0.0))
       << " (" << summary.value("ran", 0) << " points run, " << summary.value("reused", 0)
       << " reused). <a href=\"" << f.name << "/report.json\">report.json</a>, <a href=\""
       << f.name << "/points.csv\">points.csv</a>.</p>\n"
       << warningsParagraph(countWarnings(points), points.size(),
                            study.value("base_case", json::object()).value("contact", json::object()))
       << "\n";
  return html.str();
}

// A frequency response's refined peaks (report.json's curves' `peak`): where each curve's
// maximum lies and how high, with the intervals the findings compare; empty when none.
std::string refinedPeaksTable(const json& curves) {
  std::ostringstream rows;
  for (const json& c : curves) {
    if (!c.contains("peak")) continue;
    const json& p = c["peak"];
    const auto mmText = [](const json& v) { return formatFixed(1e3 * v.get<double>(), 2); };
    rows << "<tr><th>" << escaped(c["label"].get<std::string>()) << "</th><td>"
         << formatFixed(p["frequency"].get<double>(), 3) << " Hz ["
         << formatFixed(p["frequency_low"].get<double>(), 3) << ", "
         << formatFixed(p["frequency_high"].get<double>(), 3) << "]</td><td>"
         << mmText(p["rms_displacement"]) << " mm [" << mmText(p["rms_ci_low"]) << ", "
         << mmText(p["rms_ci_high"]) << "]</td><td>" << p.value("candidates", 1) << "</td></tr>\n";
  }
  if (rows.str().empty()) return "";
  return "<table class=\"parameters\"><tr><th>refined peak</th><th>frequency [where the "
         "intervals allow it]</th><th>r.m.s. [interval]</th><th>points the intervals cannot "
         "tell from it</th></tr>\n" +
         rows.str() + "</table>\n";
}

// A study's figure: its title and caption, the summary, its first curve's plots, its settings.
std::string studySection(const PaperFigure& f, const json& report) {
  std::ostringstream html;
  html << "<h2 id=\"" << f.name << "\">" << escaped(report.value("title", f.name))
       << "</h2>\n<p class=\"caption\">" << escaped(f.caption) << "</p>\n"
       << studySummary(f, report);
  const json curves = report.value("curves", json::array());
  for (const char* key : {"png", "peak_frequency_png"}) {
    if (curves.empty()) break;
    const json& curve = curves.front();
    if (curve.contains(key) && curve[key].is_string() && !curve[key].get<std::string>().empty()) {
      html << image(std::string(f.name) + "/" + curve[key].get<std::string>(), f.caption) << "\n";
    }
  }
  html << refinedPeaksTable(curves) << studyParameters(report) << "\n";
  return html.str();
}

// Figure 6's run in a sentence: its r.m.s., its wall time and the particles on the floor.
std::string runSummary(const json& result, const FloorCount* floor) {
  std::ostringstream html;
  html << "<p>r.m.s. displacement "
       << std::round(result.value("rms_displacement", 0.0) * 1e5) / 100.0 << " mm; wall time "
       << seconds(result.value("wall_seconds", 0.0));
  if (floor) {
    const Interval& n = floor->count;
    html << "; " << formatFixed(n.value, 1) << " particles on the floor over the recorded frames";
    if (n.exists()) {
      html << " [" << formatFixed(n.low, 1) << ", " << formatFixed(n.high, 1) << "] ("
           << confidenceLabel(n.confidence) << ", over " << floor->periods << " periods)";
    } else {
      html << " (no interval: fewer than 2 whole periods recorded)";
    }
  }
  html << ".</p>\n";
  return html.str();
}

// Figure 6's frames: the looping video (the contact sheet its poster) and the contact sheet.
std::string runFrames(const PaperFigure& f, const fs::path& folder) {
  std::ostringstream html;
  const std::string frames = std::string(f.name) + "/frames/";
  const bool sheet = fs::exists(folder / "frames" / "contact_sheet.png");
  if (fs::exists(folder / "frames" / "flow.mp4")) {
    // Looping and muted, so browsers play it on their own; the contact sheet until then.
    html << "<video src=\"" << escaped(frames + "flow.mp4") << "\""
         << (sheet ? " poster=\"" + escaped(frames + "contact_sheet.png") + "\"" : "")
         << " autoplay loop muted playsinline controls style=\"max-width: 100%\"></video>\n"
         << "<p class=\"caption\">The recorded periods, one a second (<a href=\""
         << escaped(frames + "flow.mp4") << "\">flow.mp4</a>, H.264; <a href=\""
         << escaped(frames + "flow.webp") << "\">flow.webp</a>, a looping animation).</p>\n";
  }
  if (sheet) {
    html << "<p>The last recorded period, eight instants in time order:</p>\n"
         << image(frames + "contact_sheet.png", f.caption) << "\n";
  }
  return html.str();
}

// A run's figure (Figure 6): title, caption, the run, its frames, warnings and settings.
std::string runSection(const PaperFigure& f, const fs::path& folder, const json& result,
                       const ReproductionData& data) {
  const auto floor = data.floorContacts.find(f.name);
  std::ostringstream html;
  html << "<h2 id=\"" << f.name << "\">Figure 6(" << f.name[4]
       << "): behaviour of the granular materials</h2>\n"
       << "<p class=\"caption\">" << escaped(f.caption) << "</p>\n"
       << runSummary(result, floor == data.floorContacts.end() ? nullptr : &floor->second)
       << runFrames(f, folder)
       << warningsParagraph(result.value("warnings", json::array()), 0,
                            result.value("case", json::object()).value("contact", json::object()))
       << "\n"
       << runParameters(result) << "\n";
  return html.str();
}

}  // namespace

std::string writeReproductionPage(const std::string& dir, const ReproductionData& data,
                                  const std::vector<ClaimCheck>& claims) {
  std::ostringstream html;
  html << pageOpening(data) << findingsTable(claims);
  for (const PaperFigure& f : paperFigures()) {
    const fs::path folder = fs::path(dir) / f.name;
    if (f.study) {
      const auto it = data.studies.find(f.name);
      if (it != data.studies.end()) html << studySection(f, it->second);
    } else if (fs::exists(folder / "result.json")) {
      html << runSection(f, folder, readJsonFile((folder / "result.json").string()), data);
    }
  }
  html << "</body>\n</html>\n";
  const std::string path = (fs::path(dir) / "index.html").string();
  writeFileAtomically(path, html.str());
  return path;
}

std::string writeReproductionReport(const std::string& dir, const ReproductionData& data,
                                    const std::vector<ClaimCheck>& claims) {
  json points = json::array(), curves = json::array(), figures = json::object();
  for (const auto& [name, report] : data.studies) {
    for (json p : report.value("points", json::array())) {
      p["figure"] = name;
      points.push_back(std::move(p));
    }
    for (json c : report.value("curves", json::array())) {
      c["figure"] = name;
      for (const char* key : {"png", "peak_frequency_png"}) {
        if (c.contains(key) && c[key].is_string() && !c[key].get<std::string>().empty()) {
          c[key] = name + "/" + c[key].get<std::string>();
        }
      }
      curves.push_back(std::move(c));
    }
    figures[name] = report;
  }
  json findings = json::array();
  for (const ClaimCheck& c : claims) {
    findings.push_back({{"number", c.number},
                        {"figures", c.figures},
                        {"statement", c.statement},
                        {"verdict", verdictName(c.verdict)},
                        {"evidence", c.evidence}});
    if (c.verdict == ClaimVerdict::Undecided) findings.back()["needed_precision"] = c.neededPrecision;
  }
  json floor = json::object();
  for (const auto& [name, n] : data.floorContacts) {
    const Interval& count = n.count;  // no interval: null ends
    const auto end = [&count](double v) { return count.exists() ? json(v) : json(nullptr); };
    floor[name] = {{"mean", count.value}, {"ci_low", end(count.low)}, {"ci_high", end(count.high)},
                   {"periods", n.periods}};
  }
  const json report = {{"points", points},      {"curves", curves},
                       {"findings", findings},  {"floor_contacts", floor},
                       {"figures", figures}};
  const std::string path = (fs::path(dir) / "report.json").string();
  writeFileAtomically(path, report.dump(1) + "\n");
  return path;
}

}  // namespace granudamp

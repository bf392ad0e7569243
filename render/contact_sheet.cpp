#include "contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "case_schema.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

constexpr int kInstants = 8, kColumns = 4;

// "L = 58 mm, N = 200, r = 3 mm, a = 1 mm, f = 11.2 Hz (excitation: base, along x)": the case as
// the paper's captions give it; a force drive's and a free decay's amplitude is not a.
std::string caseCaption(const Trajectory& t) {
  const auto [smallest, largest] = std::minmax_element(t.radii.begin(), t.radii.end());
  std::string radius = t.radii.empty() ? "-" : formatValue(1e3 * *smallest, 3);
  if (!t.radii.empty() && *largest > *smallest * (1 + 1e-6)) {
    radius += " to " + formatValue(1e3 * *largest, 3);
  }
  std::string caption = "L = " + formatValue(1e3 * t.length, 3) +
                        " mm, N = " + std::to_string(t.particleCount) + ", r = " + radius + " mm";
  const bool driven = t.mode == ExcitationMode::Base || t.mode == ExcitationMode::Prescribed;
  if (driven) caption += ", a = " + formatValue(1e3 * t.amplitude, 3) + " mm";
  if (t.mode != ExcitationMode::Free) caption += ", f = " + formatValue(t.frequency, 3) + " Hz";
  return caption + " (excitation: " + nameOf(kExcitationModes, t.mode) + ", along " +
         (t.driveAxis() == 1 ? "y" : "x") + ")";
}

// The gauge's track, its ends and middle ticked, and the marker at x against +-amplitude.
void addGauge(Marks& marks, const ContactSheetTile& tile, bool vertical, double x, double amplitude,
              float unit) {
  const PixelRect& g = tile.gauge;
  const Rgba track{0.45f, 0.47f, 0.52f, 1.0f};
  const float share = static_cast<float>(std::clamp(0.5 * (x / amplitude + 1.0), 0.0, 1.0));
  const float half = 0.5f * std::max(3.0f, 0.25f * unit);
  if (vertical) {
    const float mid = 0.5f * (g.x0 + g.x1);
    marks.segment(mid, g.y0, mid, g.y1, 2.0f, track);
    for (const float y : {g.y0, 0.5f * (g.y0 + g.y1), g.y1}) {
      marks.segment(g.x0, y, g.x1, y, 1.5f, track);
    }
    const float at = g.y1 - share * g.height();
    marks.rectangle({g.x0 - half, at - half, g.x1 + half, at + half}, kMarker);
  } else {
    const float mid = 0.5f * (g.y0 + g.y1);
    marks.segment(g.x0, mid, g.x1, mid, 2.0f, track);
    for (const float c : {g.x0, 0.5f * (g.x0 + g.x1), g.x1}) {
      marks.segment(c, g.y0, c, g.y1, 1.5f, track);
    }
    const float at = g.x0 + share * g.width();
    marks.rectangle({at - half, g.y0 - half, at + half, g.y1 + half}, kMarker);
  }
}

}  // namespace

std::vector<std::size_t> contactSheetFrames(const Trajectory& t) {
  const double end = t.frames.back().time;
  const double period = t.frequency > 0.0 ? 1.0 / t.frequency : end - t.frames.front().time;
  std::vector<std::size_t> chosen;
  std::size_t nearest = 0;
  for (int j = 0; j < kInstants; ++j) {
    const double wanted = end - period * (kInstants - 1 - j) / kInstants;
    // The frames are in time order, so the nearest one only moves forward.
    while (nearest + 1 < t.frames.size() && std::abs(t.frames[nearest + 1].time - wanted) <=
                                                std::abs(t.frames[nearest].time - wanted)) {
      ++nearest;
    }
    if (chosen.empty() || chosen.back() != nearest) chosen.push_back(nearest);
  }
  return chosen;
}

ContactSheetLayout contactSheetLayout(const std::vector<std::size_t>& frames, double tileAspect,
                                      int driveAxis, const RenderSettings& settings) {
  ContactSheetLayout l;
  l.text = textPixelsFor(settings.height);
  l.verticalGauges = driveAxis == 1;
  const int unit = l.text.normal, line = static_cast<int>(l.text.normalLine());
  const int tileW = std::max(16, settings.width / 2);
  const int tileH = std::max(16, static_cast<int>(std::lround(tileW / tileAspect)));
  const int labelBand = (14 * line + 5) / 10, gaugeBand = (12 * line + 5) / 10;
  const int cellW = tileW + (l.verticalGauges ? gaugeBand : 0);
  const int cellH = labelBand + tileH + (l.verticalGauges ? 0 : gaugeBand);
  const int margin = unit, gap = unit;
  const int rows = (static_cast<int>(frames.size()) + kColumns - 1) / kColumns;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int x = margin + static_cast<int>(i) % kColumns * (cellW + gap);
    const int y = margin + static_cast<int>(i) / kColumns * (cellH + gap);
    ContactSheetTile tile;
    tile.frame = frames[i];
    tile.labelBaseline = static_cast<float>(y + line);
    tile.scene = {static_cast<float>(x), static_cast<float>(y + labelBand),
                  static_cast<float>(x + tileW), static_cast<float>(y + labelBand + tileH)};
    const PixelRect& s = tile.scene;
    const float band = static_cast<float>(gaugeBand);
    tile.gauge = l.verticalGauges ? PixelRect{s.x1 + 0.3f * band, s.y0 + 0.1f * s.height(),
                                              s.x1 + 0.7f * band, s.y1 - 0.1f * s.height()}
                                  : PixelRect{s.x0 + 0.1f * s.width(), s.y1 + 0.3f * band,
                                              s.x1 - 0.1f * s.width(), s.y1 + 0.7f * band};
    l.tiles.push_back(tile);
  }
  int right = margin + kColumns * cellW + (kColumns - 1) * gap;
  if (settings.colour == ColourChoice::Speed && !l.tiles.empty()) {
    l.colourBar = {static_cast<float>(right + gap), l.tiles.front().scene.y0,
                   static_cast<float>(right + gap + unit), l.tiles.back().scene.y1};
    right += gap + 6 * unit;  // the bar and its numbers
  }
  const int tilesBottom = margin + rows * cellH + (rows - 1) * gap;
  l.captionBaseline = static_cast<float>(tilesBottom + line);
  l.width = right + margin;
  l.height = tilesBottom + 2 * line + line / 2 + margin;
  return l;
}

Marks contactSheetMarks(const ContactSheetLayout& layout, const Trajectory& t,
                        const CavityTrace& trace, const RenderSettings& settings,
                        float speedScale) {
  Marks marks;
  const std::string axis = t.driveAxis() == 1 ? "y" : "x";
  const float unit = static_cast<float>(layout.text.normal);
  for (const ContactSheetTile& tile : layout.tiles) {
    const TrajectoryFrame& f = t.frames[tile.frame];
    marks.text("t = " + formatFixed(f.time, 4) + " s, " +
                   std::to_string(std::lround(f.phase) % 360) + " deg",
               tile.scene.x0, tile.labelBaseline, TextSize::Normal);
    marks.text(axis + " = " + signedMillimetres(f.cavityDisplacement), tile.scene.x1,
               tile.labelBaseline, TextSize::Normal, Anchor::Right);
    addGauge(marks, tile, layout.verticalGauges, f.cavityDisplacement, trace.amplitude, unit);
  }
  const float line = layout.text.normalLine();
  if (layout.colourBar.width() > 0.0f) {
    addColourBar(marks, layout.colourBar, 0.0f, speedScale, layout.text.smallLine());
    marks.text("m/s", layout.colourBar.x0, layout.colourBar.y1 + 1.5f * layout.text.smallLine(),
               TextSize::Small);
  }
  const double period = t.frequency > 0.0 ? 1.0 / t.frequency : 0.0;
  marks.text(caseCaption(t) + ": the last recorded period in time order, left to right, " +
                 formatValue(1e3 * period / kInstants, 3) + " ms apart",
             unit, layout.captionBaseline, TextSize::Normal);
  std::string legend;
  if (settings.colour == ColourChoice::Speed) {
    legend = "Colour: speed relative to the cavity (the bar, m/s). ";
  }
  if (settings.colour == ColourChoice::Contact) legend = "Orange: on the floor, blue: not. ";
  legend += "Red mark " + std::string(layout.verticalGauges ? "beside" : "under") +
            " each tile: the cavity's " + axis + " between " + signedMillimetres(-trace.amplitude) +
            " and " + signedMillimetres(trace.amplitude) + " (its largest |" + axis +
            "| recorded, " + trace.source + ")";
  marks.text(legend, unit, layout.captionBaseline + line, TextSize::Normal);
  return marks;
}

}  // namespace granudamp

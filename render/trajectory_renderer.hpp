#pragma once
// A recorded trajectory into PNG frames, a contact sheet of one period, and optionally a VTK
// series for ParaView.
#include <string>

#include "output_settings.hpp"

namespace granudamp {

struct RenderSummary {
  int frames = 0;
  double renderSeconds = 0.0;  // drawing and read-back
  double encodeSeconds = 0.0;  // PNG encoding and writing (overlapped with drawing)
  double wallSeconds = 0.0;    // the frame sequence end to end
  std::string contactSheet;    // path, empty when not made
};

// Reads RUN_DIR/trajectory.*, writes OUT_DIR/frame_NNNN.png, contact_sheet.png, frames.json
// (and vtk/ with a .pvd). Throws TrajectoryError (bad input) or RenderError.
RenderSummary renderTrajectory(const std::string& runDir, const std::string& outDir,
                               const RenderSettings& settings);

}  // namespace granudamp

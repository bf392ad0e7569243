#pragma once
// A recorded trajectory into PNG frames, a contact sheet of one period, and optionally a VTK
// series for ParaView.
#include <optional>
#include <string>

#include "output_settings.hpp"
#include "video_encoder.hpp"

namespace granudamp {

struct RenderSummary {
  int frames = 0;
  double renderSeconds = 0.0;  // drawing and read-back
  double encodeSeconds = 0.0;  // PNG encoding and writing (overlapped with drawing)
  double wallSeconds = 0.0;    // the frame sequence end to end
  std::string contactSheet;    // path, empty when not made
  std::optional<VideoSummary> video;  // settings.video: flow.mp4 and flow.webp
};

// Reads RUN_DIR/trajectory.*, writes OUT_DIR/frame_NNNN.png, contact_sheet.png, frames.json
// (and vtk/ with a .pvd, and flow.mp4 and flow.webp). Throws TrajectoryError (bad input) or
// RenderError; a video that cannot be made (no ffmpeg) throws after everything else is
// written.
RenderSummary renderTrajectory(const std::string& runDir, const std::string& outDir,
                               const RenderSettings& settings);

}  // namespace granudamp

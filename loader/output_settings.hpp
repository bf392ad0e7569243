#pragma once
// What a run writes besides result.json: a trajectory, and frames rendered from it.

namespace granudamp {

enum class ViewChoice { Perspective, Side, Top };
enum class ColourChoice { Speed, Contact, Single };

struct RenderSettings {
  ViewChoice view = ViewChoice::Perspective;
  int width = 1280, height = 720;  // pixels
  ColourChoice colour = ColourChoice::Speed;
  double speedMax = 0.0;           // m/s, top of the colour bar; 0: the 98th percentile
  bool contactSheet = true;
  bool marks = true;               // a band on each sphere shows its rotation
  bool vtk = false;                // also write VTK PolyData (.vtp per frame + .pvd) for ParaView
  bool video = false;              // also flow.mp4 and flow.webp (ffmpeg)
};

// Checkpoints cost a file of the state (~0.85 kB a particle) per interval: at 1 s, well under
// 1% of a run's time at any size, and a killed run loses a few minutes at most.
inline constexpr double kDefaultCheckpointInterval = 1.0;  // s simulated

struct OutputSettings {
  bool trajectory = false;
  double frameInterval = 0.0;  // s
  double span = 0.0;           // s, the last part of the excited time that is recorded
  bool render = false;         // render DIR/frames after the run
  double seriesInterval = 0.0;  // s, between the rows of DIR/timeseries.csv; 0: none
  double checkpointInterval = 0.0;  // s simulated, between checkpoints; 0: none
  RenderSettings rendering;
};

}  // namespace granudamp

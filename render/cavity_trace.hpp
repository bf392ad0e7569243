#pragma once
// The cavity's displacement over a trajectory's recorded span: what the strip under each frame
// plots and what a contact sheet's gauges measure against. From the run's timeseries.csv when
// it is finer than the frames and agrees with them, else from the frames themselves.
#include <string>
#include <vector>

#include "trajectory_file.hpp"

namespace granudamp {

struct CavityTrace {
  std::vector<double> time, displacement;  // s, m along the drive's axis; time increasing
  double amplitude = 0.0;  // m, the largest |displacement| (never 0: a still cavity gets 1 um)
  double period = 0.0;     // s, of the excitation (0: none), marked on the strip
  std::string source;      // "timeseries.csv" or "trajectory.json"
};

// RUN_DIR/timeseries.csv's rows within the frames' span when there are more of them than
// frames and they pass through every frame's displacement (a stale file from another run does
// not); else the frames' own displacements.
CavityTrace cavityTrace(const std::string& runDir, const Trajectory& t);

}  // namespace granudamp

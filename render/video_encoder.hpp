#pragma once
// Frames into a video that plays in browsers and on phones: DIR/flow.mp4 (H.264, yuv420p,
// the index at the front) through Debian's ffmpeg run as a child, each frame piped to it as
// it is drawn (never written twice), then DIR/flow.webp, a small looping animation for pages.
// Each file is written under a .part name and renamed when whole.
#include <memory>
#include <string>

#include "child_process.hpp"
#include "png_io.hpp"

namespace granudamp {

// 24 frames a second: at the default 24 frames a period, one excitation period a second.
inline constexpr int kVideoFramesPerSecond = 24;
// The animation's width at most (pixels): small enough for a page.
inline constexpr int kAnimationWidth = 480;

struct VideoSummary {
  std::string video, animation;  // paths
  double encodeSeconds = 0.0;    // after the last frame: the rest of the H.264 encode and the animation
  long videoBytes = 0, animationBytes = 0;
};

class VideoEncoder {
 public:
  // Starts ffmpeg; a missing ffmpeg is not an error yet (the frames go on: finish() says so).
  VideoEncoder(const std::string& outDir, int width, int height);
  void add(const Image& frame);
  // Ends the video and makes the animation; throws RenderError naming the problem (a missing
  // ffmpeg: the package to install).
  VideoSummary finish();

 private:
  std::string outDir_;
  std::unique_ptr<ChildProcess> ffmpeg_;
  std::string problem_;  // set when ffmpeg could not start or stopped reading
};

}  // namespace granudamp

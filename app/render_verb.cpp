// `granudamp render DIR --out FRAMES`: a run's trajectory as PNG frames.
#include <cstdio>
#include <memory>

#include "case_schema.hpp"
#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "trajectory_file.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct RenderArguments {
  std::string runDir, outDir;
  std::string view = kViews[0].name, colour = kColours[0].name;
  RenderSettings rendering;
  bool noContactSheet = false, noMarks = false;
};

}  // namespace

void printRenderSummary(const RenderSummary& s, const std::string& dir) {
  std::printf("rendered %d frames into %s: %.1f frames/s end to end (%.1f ms draw, %.1f ms "
              "encode per frame, overlapped)%s%s\n",
              s.frames, dir.c_str(), s.frames / s.wallSeconds, 1e3 * s.renderSeconds / s.frames,
              1e3 * s.encodeSeconds / s.frames, s.contactSheet.empty() ? "" : "; ",
              s.contactSheet.c_str());
  if (s.video) {
    const double seconds = static_cast<double>(s.frames) / kVideoFramesPerSecond;
    std::printf("video %s: %.2f MB for %.1f s (%.2f MB a second of video), %s: %.2f MB; "
                "%.1f s encoding after the last frame\n",
                s.video->video.c_str(), 1e-6 * static_cast<double>(s.video->videoBytes), seconds,
                1e-6 * static_cast<double>(s.video->videoBytes) / seconds,
                s.video->animation.c_str(), 1e-6 * static_cast<double>(s.video->animationBytes),
                s.video->encodeSeconds);
  }
}

Verb addRenderVerb(CLI::App& app) {
  const auto a = std::make_shared<RenderArguments>();
  RenderSettings& rendering = a->rendering;
  CLI::App* render = app.add_subcommand("render", "turn a run's trajectory into PNG frames");
  render->add_option("DIR", a->runDir, "a run's output directory (holding trajectory.json)")->required();
  render->add_option("--out", a->outDir, "directory for the frames")->required();
  render->add_option("--view", a->view, "perspective, side (x-y) or top (x-z)")
      ->check(CLI::IsMember(choiceNames(kViews)));
  render->add_option("--colour", a->colour, "speed, contact or single")
      ->check(CLI::IsMember(choiceNames(kColours)));
  render->add_option("--width", rendering.width, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--height", rendering.height, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--speed-max", rendering.speedMax, "m/s, top of the colour bar (0: auto)")
      ->check(CLI::NonNegativeNumber);
  render->add_flag("--vtk", rendering.vtk, "also write VTK PolyData and a .pvd for ParaView");
  render->add_flag("--video", rendering.video,
                   "also flow.mp4 (H.264) and flow.webp (a looping animation), through ffmpeg");
  render->add_flag("--no-contact-sheet", a->noContactSheet, "skip contact_sheet.png");
  render->add_flag("--no-marks", a->noMarks, "plain spheres, without the rotation band");
  return {render, [a] {
            RenderSettings settings = a->rendering;
            settings.view = valueNamed(kViews, a->view);
            settings.colour = valueNamed(kColours, a->colour);
            settings.contactSheet = !a->noContactSheet;
            settings.marks = !a->noMarks;
            readTrajectory(a->runDir, false);  // the index is sound before anything is written
            prepareOutputDirectory(a->outDir);
            printRenderSummary(renderTrajectory(a->runDir, a->outDir, settings), a->outDir);
            return kExitSuccess;
          }};
}

}  // namespace granudamp

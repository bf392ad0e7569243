// `granudamp render` end to end: the video (H.264, animated WebP) and a missing ffmpeg, no
// OpenGL context, and a missing or damaged trajectory refused with nothing written.
#include <nlohmann/json.hpp>

#include <cstdlib>

#include "cli_fixture.hpp"
#include "quick_case.hpp"

namespace {

using namespace granudamp_test;

// --video: flow.mp4 is H.264 in yuv420p with one video frame a frame at 24 a second (what
// ffprobe reads back), flow.webp an animated WebP, the frames' trace from the run's
// timeseries.csv; without ffmpeg on PATH the frames are still written and the error names the
// package (exit 1).
TEST_F(RenderVerb, RenderVideoIsH264WithEveryFrameAndAMissingFfmpegNamesThePackage) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true" +
                      " --set output.trajectory.frames_per_period=8 --out " + out.string()).exitCode, 0);
  const fs::path frames = dir_ / "frames";
  const Outcome o = granudamp("render " + out.string() + " --out " + frames.string() +
                              " --width 161 --height 91 --video");  // odd sides: padded
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.out.find("MB a second of video"), std::string::npos) << o.out;
  const std::string probe = (dir_ / "probe.txt").string();
  ASSERT_EQ(std::system(("ffprobe -v error -count_frames -show_entries "
                         "stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate "
                         "-of default=noprint_wrappers=1 " + (frames / "flow.mp4").string() +
                         " >" + probe).c_str()), 0);
  const std::string streams = slurp(probe);
  for (const char* line : {"codec_name=h264", "pix_fmt=yuv420p", "width=162", "height=92",
                           "r_frame_rate=24/1", "nb_read_frames=16"}) {
    EXPECT_NE(streams.find(line), std::string::npos) << line << " in " << streams;
  }
  const std::string webp = slurp(frames / "flow.webp");
  ASSERT_GT(webp.size(), 30u);
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  EXPECT_EQ(webp.substr(8, 4), "WEBP");
  EXPECT_NE(webp.find("ANIM"), std::string::npos);  // animated, not a still
  const nlohmann::json index = nlohmann::json::parse(slurp(frames / "frames.json"));
  EXPECT_EQ(index["video"]["file"], "flow.mp4");
  // The strip under the frames plots the run's time series (48 rows a period, against 8 frames).
  EXPECT_EQ(index["trace"]["source"], "timeseries.csv");
  EXPECT_EQ(index["video"]["bytes"].get<long>(), static_cast<long>(fs::file_size(frames / "flow.mp4")));

  const fs::path bare = dir_ / "no-ffmpeg";
  const Outcome missing = granudamp("render " + out.string() + " --out " + bare.string() +
                                    " --width 64 --height 36 --video", "PATH=/nonexistent");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no video: ffmpeg not found: install ffmpeg"), std::string::npos)
      << missing.err;
  EXPECT_TRUE(fs::exists(bare / "frame_0015.png"));
  EXPECT_TRUE(fs::exists(bare / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(bare / "frames.json"));
  for (const char* name : {"flow.mp4", "flow.webp", "flow.mp4.part", "flow.ffmpeg.log"}) {
    EXPECT_FALSE(fs::exists(bare / name)) << name;
  }
}

// When no OpenGL context can be had, rendering stops with the reason (exit 1). The failure
// is provoked by naming a backend this build lacks; OSMesa itself is not made to fail.
TEST_F(RenderVerb, ContextFailureIsAClearError) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true --out " +
                      out.string()).exitCode, 0);
  const Outcome o = granudamp("render " + out.string() + " --out " + (dir_ / "f").string() +
                              " --width 64 --height 36");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  ::setenv("GRANUDAMP_GL_BACKEND", "none", 1);
  const Outcome failed = granudamp("render " + out.string() + " --out " + (dir_ / "g").string());
  ::unsetenv("GRANUDAMP_GL_BACKEND");
  EXPECT_EQ(failed.exitCode, 1);
  EXPECT_NE(failed.err.find("rendering failed: GRANUDAMP_GL_BACKEND=none: no such OpenGL "
                            "backend in this build (available: osmesa)"),
            std::string::npos) << failed.err;
}

TEST_F(RenderVerb, RenderRefusesAMissingTrajectoryAndWritesNothing) {
  const Outcome o = granudamp("render " + dir_.string() + " --out " + (dir_ / "frames").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("trajectory.json: no trajectory here"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  const Outcome badView = granudamp("render " + dir_.string() + " --out x --view sideways");
  EXPECT_EQ(badView.exitCode, 2);
  // Refused for the view (before the trajectory is looked for), naming the choices.
  EXPECT_NE(badView.err.find("--view: sideways not in {perspective,side,top}"), std::string::npos)
      << badView.err;
  EXPECT_EQ(badView.err.find("no trajectory"), std::string::npos) << badView.err;
  // With a trajectory present, an unwritable --out is bad input too.
  const fs::path run = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true --out " +
                      run.string()).exitCode, 0);
  // A truncated binary is refused before anything is written.
  fs::copy(run, dir_ / "cut", fs::copy_options::recursive);
  fs::resize_file(dir_ / "cut" / "trajectory.bin", 100);
  const Outcome cut = granudamp("render " + (dir_ / "cut").string() + " --out " +
                                (dir_ / "cut-frames").string());
  EXPECT_EQ(cut.exitCode, 2);
  EXPECT_NE(cut.err.find("trajectory.bin: 100 bytes, but the index describes"), std::string::npos)
      << cut.err;
  EXPECT_FALSE(fs::exists(dir_ / "cut-frames"));
  const Outcome unwritable = granudamp("render " + run.string() + " --out /proc/granudamp-frames");
  EXPECT_EQ(unwritable.exitCode, 2);
  EXPECT_NE(unwritable.err.find("--out /proc/granudamp-frames: cannot create the directory"),
            std::string::npos) << unwritable.err;
}

}  // namespace

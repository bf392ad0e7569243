#include "video_encoder.hpp"

#include <cerrno>
#include <chrono>
#include <filesystem>

#include "offscreen_context.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMissing = "ffmpeg not found: install ffmpeg (scripts/install-deps.sh)";

std::string tail(const std::string& log) {
  return log.size() > 600 ? "..." + log.substr(log.size() - 600) : log;
}

// Runs ffmpeg to the end on `args`, its messages into `log`; throws RenderError.
void runFfmpeg(const std::vector<std::string>& args, const std::string& log) {
  try {
    ChildProcess ffmpeg("ffmpeg", args, log);
    if (ffmpeg.finish() != 0) throw RenderError("ffmpeg failed: " + tail(ffmpeg.log()));
  } catch (const SpawnError& e) {
    throw RenderError(e.error == ENOENT ? kMissing : e.what());
  }
}

// name.part -> name, once whole.
std::string keep(const fs::path& part) {
  fs::path whole = part;
  whole.replace_extension();
  fs::rename(part, whole);
  return whole.string();
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& outDir, int width, int height) : outDir_(outDir) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  try {
    ffmpeg_ = std::make_unique<ChildProcess>(
        "ffmpeg",
        std::vector<std::string>{
            "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pixel_format", "rgba",
            "-video_size", size, "-framerate", std::to_string(kVideoFramesPerSecond), "-i", "-",
            // yuv420p needs even sides; +faststart puts the index first (plays while loading).
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium",
            "-crf", "23", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
            (fs::path(outDir) / "flow.mp4.part").string()},
        (fs::path(outDir) / "flow.ffmpeg.log").string(), "", true);
  } catch (const SpawnError& e) {
    problem_ = e.error == ENOENT ? kMissing : e.what();
    std::error_code ignored;
    fs::remove(fs::path(outDir) / "flow.ffmpeg.log", ignored);  // opened before the exec failed
  }
}

void VideoEncoder::add(const Image& frame) {
  if (!problem_.empty()) return;
  if (!ffmpeg_->write(frame.rgba.data(), frame.rgba.size())) {
    problem_ = "ffmpeg stopped reading frames: " + tail(ffmpeg_->log());
  }
}

VideoSummary VideoEncoder::finish() {
  const auto begin = std::chrono::steady_clock::now();
  if (!problem_.empty()) throw RenderError(problem_);
  const std::string log = (fs::path(outDir_) / "flow.ffmpeg.log").string();
  if (ffmpeg_->finish() != 0) throw RenderError("ffmpeg failed: " + tail(ffmpeg_->log()));
  VideoSummary s;
  s.video = keep(fs::path(outDir_) / "flow.mp4.part");
  const std::string animation = (fs::path(outDir_) / "flow.webp.part").string();
  runFfmpeg({"-hide_banner", "-loglevel", "error", "-y", "-i", s.video, "-vf",
             "scale=min(" + std::to_string(kAnimationWidth) + "\\,iw):-2", "-c:v", "libwebp_anim",
             "-loop", "0", "-quality", "60", "-f", "webp", animation},
            log);
  s.animation = keep(animation);
  std::error_code ignored;
  fs::remove(log, ignored);
  s.videoBytes = static_cast<long>(fs::file_size(s.video));
  s.animationBytes = static_cast<long>(fs::file_size(s.animation));
  s.encodeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return s;
}

}  // namespace granudamp

#pragma once
/// \file
/// A run's video: every frame of the top-down view (FrameRenderer) at a fixed rate, sampled
/// from the trace (FrameTimeline), encoded by ffmpeg (FfmpegEncoder) into an H.264 file that
/// appears only once complete. `cbfstl run --video` and `cbfstl report --video` call this.

#include <cstddef>
#include <filesystem>
#include <functional>

#include "cbfstl/video/ffmpeg_encoder.hpp"
#include "cbfstl/video/frame_renderer.hpp"
#include "cbfstl/video/run_files.hpp"

namespace cbfstl::video {

struct VideoOptions {
  RenderSettings render;
  double fps = 25.0;  ///< frames per second of video = of simulated time (real-time playback)
  EncoderSettings encoder;
  void validate() const;  ///< throws cbfstl::Error naming the field and value
};

struct VideoResult {
  std::size_t frames = 0;
  FrameSize size;
  double fps = 0.0;
  double duration_s = 0.0;  ///< frames / fps: the length of the video [s]
};

/// Called after each frame sent to ffmpeg with the frames done and the total (the library
/// prints nothing; the CLI shows it). Empty: not called.
using VideoProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Renders `run` into `target` (.mp4, .mkv or .mov). Throws cbfstl::Error for bad options, a
/// missing ffmpeg, or a failed encoding; `target` is then left as it was.
VideoResult render_video(const RunFiles& run, const std::filesystem::path& target,
                         const VideoOptions& options = {}, const VideoProgress& progress = {});

/// The same for the run directory `run_dir` (scene.json, trace.csv, people.csv).
VideoResult render_run_video(const std::filesystem::path& run_dir,
                             const std::filesystem::path& target, const VideoOptions& options = {},
                             const VideoProgress& progress = {});

}  // namespace cbfstl::video

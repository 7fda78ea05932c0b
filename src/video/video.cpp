#include "cbfstl/video/video.hpp"

#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/video/frame_timeline.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::video {

namespace {
// Above this, frames would be sampled faster than any trace we write (50 Hz) by far.
constexpr double kMaxFps = 240.0;
}  // namespace

void VideoOptions::validate() const {
  render.validate();
  encoder.validate();
  cbfstl::internal::require(fps > 0.0 && fps <= kMaxFps, "video fps", fps,
                            "must be in (0, " + cbfstl::internal::format_number(kMaxFps) + "]");
}

VideoResult render_video(const RunFiles& run, const std::filesystem::path& target,
                         const VideoOptions& options, const VideoProgress& progress) {
  options.validate();
  const FrameTimeline timeline(run.start_time(), run.end_time(), options.fps);
  FrameRenderer renderer(run, options.render);
  FfmpegEncoder encoder(target, options.render.size, options.fps, options.encoder);
  for (std::size_t k = 0; k < timeline.frame_count(); ++k) {
    renderer.render(timeline.frame_time(k));
    encoder.write_frame(renderer.bgra());
    if (progress) progress(k + 1, timeline.frame_count());
  }
  encoder.finish();
  return {timeline.frame_count(), options.render.size, options.fps,
          static_cast<double>(timeline.frame_count()) / options.fps};
}

VideoResult render_run_video(const std::filesystem::path& run_dir,
                             const std::filesystem::path& target, const VideoOptions& options,
                             const VideoProgress& progress) {
  options.validate();  // before reading the files: a bad option is the quicker error to fix
  const RunFiles run = load_run_files(run_dir);
  return render_video(run, target, options, progress);
}

}  // namespace cbfstl::video

// The plugin's side: cbfstl::video behind the table of video_plugin.hpp.

#include "video_plugin.hpp"

#include <fmt/core.h>

#include <exception>
#include <utility>

#include "cbfstl/video/video.hpp"

namespace cbfstl::app {
namespace {

video::VideoOptions options_of(const VideoArguments& args) {
  video::VideoOptions options;
  options.render.size = video::parse_frame_size(args.size);
  options.fps = args.fps;
  return options;
}

std::string written_line(const VideoArguments& args, const video::VideoResult& result) {
  return fmt::format("wrote {} ({} frames, {}x{} at {:g} fps, {:.1f} s)", args.file, result.frames,
                     result.size.width, result.size.height, result.fps, result.duration_s);
}

// Runs `body`, turning any exception into the outcome's error.
template <typename Body>
VideoOutcome guarded(Body&& body) noexcept {
  VideoOutcome outcome;
  try {
    body(outcome);
  } catch (const std::exception& e) {
    outcome.error = e.what();
  } catch (...) {
    outcome.error = "unknown error in the video plugin";
  }
  return outcome;
}

VideoOutcome check_size(const std::string& text) {
  return guarded([&](VideoOutcome&) {
    video::RenderSettings{.size = video::parse_frame_size(text)}.validate();
  });
}

VideoOutcome check_container(const std::string& file) {
  return guarded([&](VideoOutcome&) { (void)video::container_for(file); });
}

VideoOutcome check_target(const std::string& file, const std::filesystem::path& created_dir) {
  return guarded([&](VideoOutcome&) { video::check_target(file, {}, created_dir); });
}

VideoOutcome render_dir(const std::filesystem::path& run_dir, const VideoArguments& args,
                        const VideoProgressFn& progress) {
  return guarded([&](VideoOutcome& outcome) {
    outcome.written =
        written_line(args, video::render_run_video(run_dir, args.file, options_of(args), progress));
  });
}

VideoOutcome render_run(io::RunData&& run, const std::filesystem::path& run_dir,
                        const VideoArguments& args, const VideoProgressFn& progress) {
  return guarded([&](VideoOutcome& outcome) {
    const video::VideoOptions options = options_of(args);
    options.validate();  // before binding the run, as render_run_video does
    const video::RunFiles files(std::move(run), run_dir);
    outcome.written = written_line(args, video::render_video(files, args.file, options, progress));
  });
}

constexpr VideoPlugin kPlugin{.version = kVideoPluginVersion,
                              .check_size = check_size,
                              .check_container = check_container,
                              .check_target = check_target,
                              .render_dir = render_dir,
                              .render_run = render_run};

}  // namespace
}  // namespace cbfstl::app

extern "C" __attribute__((visibility("default"))) const cbfstl::app::VideoPlugin*
cbfstl_video_plugin() {
  return &cbfstl::app::kPlugin;
}

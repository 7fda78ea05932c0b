#include "video_options.hpp"

#include <fmt/core.h>

#include "cbfstl/error.hpp"
#include "cbfstl/video/video.hpp"

namespace cbfstl::app {
namespace {

// A CLI11 check from a library check that throws: bad video options are rejected when the
// command line is read, before a long simulation runs.
CLI::Validator library_check(std::string name, void (*check)(const std::string&)) {
  return CLI::Validator(
      [check](std::string& value) {
        try {
          check(value);
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      },
      "", std::move(name));
}

void check_size(const std::string& text) {
  video::RenderSettings{.size = video::parse_frame_size(text)}.validate();
}

void check_container(const std::string& file) { (void)video::container_for(file); }

}  // namespace

void add_video_options(CLI::App* cmd, VideoArguments& args) {
  cmd->add_option("--video", args.file,
                  "Also render the top-down view into this video (.mp4, .mkv or .mov; H.264 "
                  "by ffmpeg), one frame per 1/fps s of simulated time; see docs/video.md")
      ->type_name("FILE")
      ->check(library_check("VIDEO", check_container));
  cmd->add_option("--video-fps", args.fps, "Frames per second of the video")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  cmd->add_option("--video-size", args.size, "Frame size WIDTHxHEIGHT [px], both even")
      ->type_name("WxH")
      ->check(library_check("SIZE", check_size))
      ->capture_default_str();
}

namespace {

video::VideoOptions options_of(const VideoArguments& args) {
  video::VideoOptions options;
  options.render.size = video::parse_frame_size(args.size);
  options.fps = args.fps;
  return options;
}

void print_written(const VideoArguments& args, const video::VideoResult& result) {
  fmt::print("wrote {} ({} frames, {}x{} at {:g} fps, {:.1f} s)\n", args.file, result.frames,
             result.size.width, result.size.height, result.fps, result.duration_s);
}

}  // namespace

void write_video_if_requested(const std::filesystem::path& run_dir, const VideoArguments& args) {
  if (args.file.empty()) return;
  print_written(args, video::render_run_video(run_dir, args.file, options_of(args)));
}

void write_video_if_requested(io::RunData&& run, const std::filesystem::path& run_dir,
                              const VideoArguments& args) {
  if (args.file.empty()) return;
  const video::VideoOptions options = options_of(args);
  options.validate();  // before binding the run, as render_run_video does
  const video::RunFiles files(std::move(run), run_dir);
  print_written(args, video::render_video(files, args.file, options));
}

}  // namespace cbfstl::app

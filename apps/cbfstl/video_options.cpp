#include "video_options.hpp"

#include <fmt/core.h>

#include <cstddef>
#include <cstdio>
#include <utility>

#include "cbfstl/error.hpp"

namespace cbfstl::app {
namespace {

using Check = VideoOutcome (*VideoPlugin::*)(const std::string&);

// A CLI11 check from a plugin check: bad video options are rejected when the command line is
// read, before a long simulation runs. The plugin is loaded only if the option is given.
CLI::Validator plugin_check(std::string name, Check check) {
  return CLI::Validator(
      [check](std::string& value) {
        try {
          return (video_plugin().*check)(value).error;
        } catch (const Error& e) {
          return std::string(e.what());
        }
      },
      "", std::move(name));
}

// Progress of a render on stderr, a line at every tenth of the frames: a long render (a minute
// of 1080p is ~1500 frames, tens of seconds) shows that it is moving and how far it is, in a
// terminal and in a log alike.
VideoProgressFn progress_printer(const char* command) {
  return [command, shown = std::size_t{0}](std::size_t done, std::size_t total) mutable {
    const std::size_t tenth = total == 0 ? 10 : done * 10 / total;
    if (tenth <= shown) return;  // the last frame is always the tenth tenth
    shown = tenth;
    fmt::print(stderr, "cbfstl {}: video: {}/{} frames ({} %)\n", command, done, total, tenth * 10);
    std::fflush(stderr);
  };
}

void finish(const VideoOutcome& outcome) {
  if (!outcome.error.empty()) throw Error(outcome.error);
  fmt::print("{}\n", outcome.written);
}

}  // namespace

void add_video_options(CLI::App* cmd, VideoArguments& args) {
  cmd->add_option("--video", args.file,
                  "Also render the top-down view into this video (.mp4, .mkv or .mov; H.264 "
                  "by ffmpeg), one frame per 1/fps s of simulated time; see docs/video.md")
      ->type_name("FILE")
      ->check(plugin_check("VIDEO", &VideoPlugin::check_container));
  cmd->add_option("--video-fps", args.fps, "Frames per second of the video")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  cmd->add_option("--video-size", args.size, "Frame size WIDTHxHEIGHT [px], both even")
      ->type_name("WxH")
      ->check(plugin_check("SIZE", &VideoPlugin::check_size))
      ->capture_default_str();
}

void check_video_target(const VideoArguments& args, const std::filesystem::path& created_dir) {
  if (args.file.empty()) return;
  const VideoOutcome outcome = video_plugin().check_target(args.file, created_dir);
  if (!outcome.error.empty()) throw Error("--video: " + outcome.error);
}

void write_video_if_requested(const std::filesystem::path& run_dir, const VideoArguments& args) {
  if (args.file.empty()) return;
  finish(video_plugin().render_dir(run_dir, args, progress_printer("report")));
}

void write_video_if_requested(io::RunData&& run, const std::filesystem::path& run_dir,
                              const VideoArguments& args) {
  if (args.file.empty()) return;
  finish(video_plugin().render_run(std::move(run), run_dir, args, progress_printer("run")));
}

}  // namespace cbfstl::app

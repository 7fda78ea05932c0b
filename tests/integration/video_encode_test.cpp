// Encoding a run with ffmpeg: the file decodes (ffprobe) with the frame size and the number of
// frames asked for; ffmpeg missing, ffmpeg failing, a bad target or an abandoned encoding
// leave the target as it was and no temporary file, with a message that says why.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/video/video.hpp"
#include "support/video_fixtures.hpp"

namespace cbfstl::video {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Probe {
  int width = 0, height = 0;
  long frames = 0;
  double duration = 0.0;
};

// ffprobe's view of the first video stream.
Probe ffprobe(const fs::path& file) {
  const std::string command =
      "ffprobe -v error -select_streams v:0 -show_entries stream=width,height,nb_frames,duration "
      "-of json '" +
      file.string() + "'";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (pipe == nullptr) return {};
  std::string out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  EXPECT_EQ(::pclose(pipe), 0) << out;
  const auto stream = nlohmann::json::parse(out).at("streams").at(0);
  return {stream.at("width").get<int>(), stream.at("height").get<int>(),
          std::stol(stream.at("nb_frames").get<std::string>()),
          std::stod(stream.at("duration").get<std::string>())};
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string content(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const auto& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

class VideoEncode : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_video_fixture(dir_.path());
    options_.render.size = {320, 240};
    options_.fps = 10.0;
  }
  [[nodiscard]] fs::path target() const { return dir_.path() / "run.mp4"; }

  test::ScratchDir dir_;
  VideoOptions options_;
};

TEST_F(VideoEncode, TheFileDecodesWithTheSizeAndLengthAskedFor) {
  const VideoResult result = render_run_video(dir_.path(), target(), options_);
  // 4 s at 10 frames/s: frames at 0, 0.1, ..., 4.0.
  EXPECT_EQ(result.frames, 41u);
  EXPECT_DOUBLE_EQ(result.duration_s, 4.1);
  const Probe probe = ffprobe(target());
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  EXPECT_EQ(probe.frames, 41);
  EXPECT_NEAR(probe.duration, 4.1, 1.0 / options_.fps + 1e-6);
  EXPECT_THAT(entries(dir_.path()),
              ::testing::ElementsAre("people.csv", "run.mp4", "scene.json", "trace.csv"));
}

TEST_F(VideoEncode, MissingFfmpegIsReportedAndWritesNothing) {
  options_.encoder.program = "cbfstl-no-such-ffmpeg";
  EXPECT_THAT(error_of([&] { (void)render_run_video(dir_.path(), target(), options_); }),
              HasSubstr("cbfstl-no-such-ffmpeg not found on PATH: install it"));
  options_.encoder.program = "/nonexistent/bin/ffmpeg";
  EXPECT_THAT(error_of([&] { (void)render_run_video(dir_.path(), target(), options_); }),
              HasSubstr("/nonexistent/bin/ffmpeg not found"));
  EXPECT_THAT(entries(dir_.path()),
              ::testing::ElementsAre("people.csv", "scene.json", "trace.csv"));
}

TEST_F(VideoEncode, AFailingFfmpegKeepsTheOldFileAndSaysWhy) {
  { std::ofstream(target()) << "old"; }
  options_.encoder.preset = "no-such-preset";
  const std::string message =
      error_of([&] { (void)render_run_video(dir_.path(), target(), options_); });
  EXPECT_THAT(message, HasSubstr(target().string() + ": "));
  EXPECT_THAT(message, HasSubstr("exited with status"));
  EXPECT_THAT(message, HasSubstr("ffmpeg said:"));
  EXPECT_THAT(message, HasSubstr("no-such-preset"));  // from ffmpeg's own stderr
  EXPECT_EQ(content(target()), "old");
  EXPECT_THAT(entries(dir_.path()),
              ::testing::ElementsAre("people.csv", "run.mp4", "scene.json", "trace.csv"));
}

TEST_F(VideoEncode, BadTargetsAreRejectedBeforeRendering) {
  EXPECT_THAT(
      error_of([&] { (void)render_run_video(dir_.path(), dir_.path() / "run.avi", options_); }),
      HasSubstr("run.avi: video extension '.avi' is not supported: use .mp4, .mkv or "
                ".mov"));
  EXPECT_THAT(error_of([&] {
                (void)render_run_video(dir_.path(), dir_.path() / "no" / "run.mp4", options_);
              }),
              HasSubstr("does not exist"));
  options_.fps = 0.0;
  EXPECT_THAT(error_of([&] { (void)render_run_video(dir_.path(), target(), options_); }),
              HasSubstr("video fps = 0"));
}

TEST_F(VideoEncode, AnAbandonedEncodingLeavesNoFile) {
  {
    FfmpegEncoder encoder(target(), {320, 240}, 10.0);
    const std::vector<std::uint8_t> frame(4u * 320u * 240u, 128);
    encoder.write_frame(frame);
    encoder.write_frame(frame);
    EXPECT_EQ(encoder.frames_written(), 2u);
    EXPECT_THAT(error_of([&] { encoder.write_frame(std::span(frame).first(100)); }),
                HasSubstr("frame of 100 bytes, expected 307200"));
  }  // destroyed without finish(): an exception unwinding through the caller
  EXPECT_THAT(entries(dir_.path()),
              ::testing::ElementsAre("people.csv", "scene.json", "trace.csv"));
}

TEST_F(VideoEncode, ReplacesAnExistingFileInAnotherContainer) {
  const fs::path mov = dir_.path() / "run.mov";
  { std::ofstream(mov) << "old"; }
  options_.fps = 5.0;
  (void)render_run_video(dir_.path(), mov, options_);
  EXPECT_EQ(ffprobe(mov).frames, 21);  // 0, 0.2, ..., 4.0
  EXPECT_EQ(container_for("a.mkv"), "matroska");
}

}  // namespace
}  // namespace cbfstl::video

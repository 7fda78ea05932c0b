#pragma once
/// \file
/// Encoding frames with the ffmpeg program (Debian's `ffmpeg` package): ffmpeg is started
/// directly (posix_spawn, no shell) with raw BGRA frames on a pipe as its input and H.264
/// (libx264, yuv420p) as its output, into a temporary file beside the target that is renamed
/// over the target only once ffmpeg has succeeded. A failed or abandoned encoding leaves the
/// target as it was and no temporary file.

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include "cbfstl/video/frame_renderer.hpp"

namespace cbfstl::video {

struct EncoderSettings {
  /// The ffmpeg program: searched on PATH unless it contains a '/'.
  std::string program = "ffmpeg";
  /// x264 constant rate factor, 0-51 (lower = better, larger). 20 keeps thin lines and text
  /// crisp on flat-coloured drawings.
  int crf = 20;
  /// x264 speed preset; "veryfast" encodes this kind of picture several times faster than
  /// "medium" for a few percent more bytes.
  std::string preset = "veryfast";
  void validate() const;  ///< throws cbfstl::Error naming the field and value
};

/// The container for a target's extension: `.mp4` (mp4), `.mkv` (matroska), `.mov` (mov).
/// Throws cbfstl::Error naming the file for any other extension.
[[nodiscard]] std::string container_for(const std::filesystem::path& target);

/// What FfmpegEncoder's constructor would refuse, checked without starting anything, so that a
/// command can say it before a long simulation: the extension (container_for), the target's
/// directory (exists and is writable; `created_dir`, if given, is one the caller creates before
/// encoding, such as the run's --out directory, and is then not required to exist yet) and the
/// program (an executable on PATH, or at its path if it contains a '/'). Throws cbfstl::Error
/// naming the file, directory or program.
void check_target(const std::filesystem::path& target, const EncoderSettings& settings = {},
                  const std::filesystem::path& created_dir = {});

class FfmpegEncoder {
 public:
  /// Starts ffmpeg for `size` frames at `fps` [1/s]. Throws cbfstl::Error when the target's
  /// extension is not supported, its directory does not exist, or ffmpeg cannot be started
  /// (`video: ffmpeg not found on PATH: install it (Debian: apt-get install ffmpeg)`).
  FfmpegEncoder(const std::filesystem::path& target, FrameSize size, double fps,
                const EncoderSettings& settings = {});
  /// Without a successful finish(): stops ffmpeg and removes the temporary file.
  ~FfmpegEncoder();
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  /// Sends one frame: height rows of 4 * width bytes, B G R A. Throws cbfstl::Error for a frame
  /// of the wrong size, or if ffmpeg stopped (its exit status and the end of what it printed).
  void write_frame(std::span<const std::uint8_t> bgra);

  /// Ends the input, waits for ffmpeg and, if it succeeded, renames the temporary file over the
  /// target. Throws cbfstl::Error with ffmpeg's exit status and the end of its stderr otherwise
  /// (the temporary file is removed, the target left as it was).
  void finish();

  [[nodiscard]] std::size_t frames_written() const noexcept { return frames_; }
  /// The file ffmpeg writes until finish() renames it.
  [[nodiscard]] const std::filesystem::path& temporary_file() const noexcept { return temp_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  int wait_for_exit();
  [[nodiscard]] std::string stderr_tail() const;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::size_t frame_bytes_ = 0;
  std::size_t frames_ = 0;
  pid_t pid_ = -1;
  int input_ = -1;               // write end of ffmpeg's stdin pipe
  std::FILE* errors_ = nullptr;  // ffmpeg's stderr, an anonymous temporary file
};

}  // namespace cbfstl::video

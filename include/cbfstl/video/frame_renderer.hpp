#pragma once
/// \file
/// Draws a run's top-down view, one frame at a time, into an image in memory (Cairo): the scene
/// (walls, obstacles, places, regions with names), the pedestrians with velocity arrows and
/// personal space, the robot with heading, footprint and safety radius, the user, the FOV wedge
/// (green while the user is inside the sector, red when not), trails, and a status panel with
/// the time, the spec clock, the controller status and each task's state and window.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>

#include "cbfstl/io/outputs/scene.hpp"
#include "cbfstl/video/run_files.hpp"

namespace cbfstl::video {

struct FrameSize {
  int width = 1280;  ///< [px]
  int height = 720;  ///< [px]
};

/// Parses `WIDTHxHEIGHT`, e.g. `1280x720`. Throws cbfstl::Error naming the text otherwise.
[[nodiscard]] FrameSize parse_frame_size(std::string_view text);

struct RenderSettings {
  /// Frame size [px]. Both even (H.264 with 4:2:0 chroma needs it), 320x240 to 7680x4320.
  FrameSize size;
  /// Length of the robot's and the user's trails [s]; 0 = from the start of the run.
  double trail_seconds = 0.0;
  /// Throws cbfstl::Error naming the field and value, e.g. `video size = 1281x720: width must
  /// be even`.
  void validate() const;
};

class FrameRenderer {
 public:
  /// Lays the scene out and draws its static part once. `run` must outlive the renderer.
  /// Throws cbfstl::Error for invalid settings or if Cairo cannot allocate the image.
  explicit FrameRenderer(const RunFiles& run, const RenderSettings& settings = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Draws the run as it was at time `t` [s]: the last trace sample at or before t.
  void render(double t);

  /// The last rendered frame: height rows of 4 * width bytes, B G R A per pixel (Cairo's
  /// ARGB32 on a little-endian machine, ffmpeg's `bgra`), fully opaque.
  [[nodiscard]] std::span<const std::uint8_t> bgra() const noexcept;
  [[nodiscard]] int width() const noexcept;
  [[nodiscard]] int height() const noexcept;

  /// Where a world point [m] lands in the frame [px] (x right, y down).
  [[nodiscard]] std::array<double, 2> to_pixel(const io::ScenePoint& world) const noexcept;

  /// Saves the last rendered frame as PNG (for looking at a frame, and for test artifacts).
  /// Throws cbfstl::Error naming the path on failure.
  void write_png(const std::filesystem::path& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cbfstl::video

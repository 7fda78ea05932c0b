#pragma once
/// \file
/// Which trace sample each video frame shows. Frames are at fixed times t_0 + k / fps; frame k
/// shows the last sample at or before its time (the trace holds each row over [t_k, t_k + T),
/// docs/outputs.md, so the previous sample is the state at that moment, never one from the
/// future).

#include <cstddef>
#include <span>

namespace cbfstl::video {

class FrameTimeline {
 public:
  /// Frames covering [start, end] [s] at `fps` [1/s]: frame 0 at `start`, the last one at or
  /// just before `end`, so floor((end - start) * fps) + 1 frames. Throws cbfstl::Error for
  /// fps <= 0, non-finite times or end < start.
  FrameTimeline(double start, double end, double fps);

  [[nodiscard]] std::size_t frame_count() const noexcept { return count_; }
  [[nodiscard]] double fps() const noexcept { return fps_; }
  /// Time of frame k [s] (computed from k, so it does not drift over long runs).
  [[nodiscard]] double frame_time(std::size_t k) const noexcept;

 private:
  double start_;
  double fps_;
  std::size_t count_;
};

/// The index of the last of the strictly increasing `times` that is <= t (with a tolerance of
/// 1e-9 s, so that a frame exactly on a sample shows that sample despite rounding); 0 when t is
/// before the first. `times` must not be empty.
[[nodiscard]] std::size_t previous_sample(std::span<const double> times, double t) noexcept;

/// Walks the samples forward for increasing times: amortised O(1) per frame instead of a
/// binary search. Falls back to the search when asked for an earlier time.
class SampleCursor {
 public:
  explicit SampleCursor(std::span<const double> times) noexcept : times_(times) {}
  [[nodiscard]] std::size_t at(double t) noexcept;

 private:
  std::span<const double> times_;
  std::size_t index_ = 0;
};

}  // namespace cbfstl::video

#include "cbfstl/video/frame_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cbfstl/error.hpp"

namespace cbfstl::video {
namespace {

// Sample times and frame times are both rounded doubles; a frame that falls on a sample up to
// this much early still shows it.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

FrameTimeline::FrameTimeline(double start, double end, double fps) : start_(start), fps_(fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw Error("video fps = " + std::to_string(fps) + ": must be > 0");
  }
  if (!std::isfinite(start) || !std::isfinite(end) || end < start) {
    throw Error("video time span [" + std::to_string(start) + ", " + std::to_string(end) +
                "]: must be finite with end >= start");
  }
  count_ = static_cast<std::size_t>(std::floor((end - start) * fps + kTimeTolerance * fps)) + 1;
}

double FrameTimeline::frame_time(std::size_t k) const noexcept {
  return start_ + static_cast<double>(k) / fps_;
}

std::size_t previous_sample(std::span<const double> times, double t) noexcept {
  const auto after = std::upper_bound(times.begin(), times.end(), t + kTimeTolerance);
  return after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
}

std::size_t SampleCursor::at(double t) noexcept {
  if (times_.empty()) return 0;
  if (times_[index_] > t + kTimeTolerance) {
    index_ = previous_sample(times_, t);
    return index_;
  }
  while (index_ + 1 < times_.size() && times_[index_ + 1] <= t + kTimeTolerance) ++index_;
  return index_;
}

}  // namespace cbfstl::video

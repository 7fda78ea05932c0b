// Which trace sample each frame shows: frame times at a fixed rate from the first sample, the
// previous sample at each (never one from the future), and the cursor agreeing with the search.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/video/frame_timeline.hpp"

namespace cbfstl::video {
namespace {

TEST(VideoFrameTimeline, CoversTheSpanAtTheRate) {
  const FrameTimeline timeline(0.0, 4.0, 25.0);
  EXPECT_EQ(timeline.frame_count(), 101u);  // 0, 0.04, ..., 4.0
  EXPECT_DOUBLE_EQ(timeline.frame_time(0), 0.0);
  EXPECT_DOUBLE_EQ(timeline.frame_time(100), 4.0);
  EXPECT_DOUBLE_EQ(timeline.frame_time(25), 1.0);
}

TEST(VideoFrameTimeline, LastFrameAtOrBeforeTheEnd) {
  EXPECT_EQ(FrameTimeline(0.0, 3.99, 25.0).frame_count(), 100u);  // last frame at 3.96
  EXPECT_EQ(FrameTimeline(2.0, 2.0, 25.0).frame_count(), 1u);     // one sample, one frame
  // 150 s of a 50 Hz trace: the end time 149.98 is not a multiple of 1/25 s.
  EXPECT_EQ(FrameTimeline(0.0, 149.98, 25.0).frame_count(), 3750u);
  // An end that is a multiple up to rounding still gets its frame.
  EXPECT_EQ(FrameTimeline(0.0, 0.1 * 3, 10.0).frame_count(), 4u);
}

TEST(VideoFrameTimeline, FrameTimesDoNotDrift) {
  const FrameTimeline timeline(0.5, 1000.5, 30.0);
  EXPECT_DOUBLE_EQ(timeline.frame_time(30000), 1000.5);
}

TEST(VideoFrameTimeline, RejectsBadArguments) {
  EXPECT_THROW((void)FrameTimeline(0.0, 1.0, 0.0), Error);
  EXPECT_THROW((void)FrameTimeline(0.0, 1.0, -25.0), Error);
  EXPECT_THROW((void)FrameTimeline(1.0, 0.0, 25.0), Error);
  try {
    (void)FrameTimeline(0.0, 1.0, 0.0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fps = 0"), std::string::npos) << e.what();
  }
}

TEST(VideoPreviousSample, HoldsTheLastSampleAtOrBeforeTheTime) {
  const std::vector<double> times = {0.0, 0.02, 0.04, 0.06};
  EXPECT_EQ(previous_sample(times, -1.0), 0u);  // before the first: the first
  EXPECT_EQ(previous_sample(times, 0.0), 0u);
  EXPECT_EQ(previous_sample(times, 0.019), 0u);  // not the nearer next one: the held one
  EXPECT_EQ(previous_sample(times, 0.02), 1u);
  EXPECT_EQ(previous_sample(times, 0.03), 1u);
  EXPECT_EQ(previous_sample(times, 0.06), 3u);
  EXPECT_EQ(previous_sample(times, 99.0), 3u);
  // A frame time a rounding error before a sample shows that sample.
  EXPECT_EQ(previous_sample(times, 0.04 - 1e-13), 2u);
}

TEST(VideoSampleCursor, AgreesWithTheSearchForwardAndBackward) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> gap(0.001, 0.1);
  std::vector<double> times = {0.0};
  for (int i = 0; i < 500; ++i) times.push_back(times.back() + gap(rng));
  SampleCursor cursor(times);
  std::uniform_real_distribution<double> any(-1.0, times.back() + 1.0);
  // Mostly increasing queries (the video), with jumps back (re-rendering a frame).
  double t = -0.5;
  for (int i = 0; i < 2000; ++i) {
    t = (i % 97 == 0) ? any(rng) : t + 0.3 * gap(rng);
    ASSERT_EQ(cursor.at(t), previous_sample(times, t)) << "t = " << t;
  }
}

}  // namespace
}  // namespace cbfstl::video

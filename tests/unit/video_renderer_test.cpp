// Drawing frames: the robot, the user and the pedestrians are where the trace says, in their
// colours; the FOV wedge turns from green to red when the user leaves the sector; absent
// pedestrians are not drawn; a frame depends only on its time. Also writes the fixture's frame
// at t = 1 s as video_renderer_frame.png in the working directory (a test artifact to look at).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/video/frame_renderer.hpp"
#include "support/video_fixtures.hpp"

namespace cbfstl::video {
namespace {

using F = test::VideoFixture;

struct Rgb {
  int r, g, b;
};

class VideoRenderer : public ::testing::Test {
 protected:
  void SetUp() override { test::write_video_fixture(dir_.path()); }

  // The colour at world point p in the last frame.
  [[nodiscard]] static Rgb at(const FrameRenderer& renderer, io::ScenePoint p) {
    const auto [x, y] = renderer.to_pixel(p);
    const int col = static_cast<int>(std::floor(x)), row = static_cast<int>(std::floor(y));
    EXPECT_TRUE(col >= 0 && col < renderer.width() && row >= 0 && row < renderer.height());
    const std::size_t i = 4 * (static_cast<std::size_t>(row) * renderer.width() + col);
    const auto px = renderer.bgra();
    return {px[i + 2], px[i + 1], px[i]};
  }

  static void expect_near(Rgb actual, Rgb expected, int tolerance, const char* what) {
    EXPECT_NEAR(actual.r, expected.r, tolerance) << what;
    EXPECT_NEAR(actual.g, expected.g, tolerance) << what;
    EXPECT_NEAR(actual.b, expected.b, tolerance) << what;
  }

  test::ScratchDir dir_;
};

// The palette's colours (src/video/palette.hpp) as the test expects them on screen.
constexpr Rgb kRobot{0xe8, 0x59, 0x0c};
constexpr Rgb kUser{0x19, 0x71, 0xc2};
constexpr Rgb kPedestrian{0x70, 0x48, 0xe8};

TEST_F(VideoRenderer, TheRobotAndTheUserAreWhereTheTraceSays) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run);
  for (const double t : {0.0, 1.0, 2.5, 4.0}) {
    renderer.render(t);
    // Beside the centre (the heading tick and the velocity arrow run along +x).
    expect_near(at(renderer, {F::robot_x(t), F::kRobotY + 0.2}), kRobot, 12, "robot body");
    expect_near(at(renderer, {F::robot_x(t) - F::kUserLag, F::kRobotY + 0.15}), kUser, 12,
                "user body");
  }
}

TEST_F(VideoRenderer, TheFovWedgeIsGreenWhileTheUserIsInsideAndRedAfter) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run);
  // A point inside the sector (behind the robot, 20 deg off its axis, 2 m away), clear of the
  // user, the trails and the obstacles.
  const auto in_wedge = [](double t) {
    const double a = std::numbers::pi - 20.0 * std::numbers::pi / 180.0;
    return io::ScenePoint{F::robot_x(t) + 2.0 * std::cos(a), F::kRobotY + 2.0 * std::sin(a)};
  };
  renderer.render(1.0);  // user in view (fov.h1, fov.h2 >= 0)
  const Rgb inside = at(renderer, in_wedge(1.0));
  EXPECT_GT(inside.g, inside.r + 10);
  EXPECT_GT(inside.g, inside.b + 10);
  renderer.render(3.0);  // fov.h1 < 0
  const Rgb outside = at(renderer, in_wedge(3.0));
  EXPECT_GT(outside.r, outside.g + 10);
  EXPECT_GT(outside.r, outside.b + 10);
  // Outside the wedge (in front of the robot) the floor is neither.
  const Rgb ahead = at(renderer, {F::robot_x(3.0) + 1.5, F::kRobotY + 0.7});
  EXPECT_NEAR(ahead.r, ahead.g, 8);
}

TEST_F(VideoRenderer, APedestrianIsDrawnOnlyWhilePresent) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run);
  // Before it appears, people.csv holds its first known position, (8, 5).
  const io::ScenePoint first = {F::pedestrian_x(F::kPedestrianAppearsAt) + 0.1,
                                F::kPedestrianY + 0.1};
  renderer.render(0.5);
  EXPECT_GT(at(renderer, first).b, 200) << "an absent pedestrian is drawn";
  renderer.render(F::kPedestrianAppearsAt);
  expect_near(at(renderer, first), kPedestrian, 12, "pedestrian body");
  renderer.render(2.0);
  expect_near(at(renderer, {F::pedestrian_x(2.0) + 0.1, F::kPedestrianY + 0.1}), kPedestrian, 12,
              "pedestrian body");
}

TEST_F(VideoRenderer, AFrameDependsOnlyOnItsTime) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run, {.size = {640, 360}});
  renderer.render(3.0);
  const std::vector<std::uint8_t> first(renderer.bgra().begin(), renderer.bgra().end());
  renderer.render(1.0);
  const std::vector<std::uint8_t> other(renderer.bgra().begin(), renderer.bgra().end());
  renderer.render(3.0);  // back in time: the cursor must search again
  const std::vector<std::uint8_t> again(renderer.bgra().begin(), renderer.bgra().end());
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  EXPECT_EQ(first.size(), 4u * 640u * 360u);
}

TEST_F(VideoRenderer, EveryPixelIsOpaque) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run, {.size = {320, 240}});
  renderer.render(2.0);
  const auto px = renderer.bgra();
  for (std::size_t i = 3; i < px.size(); i += 4) ASSERT_EQ(px[i], 255) << "pixel " << i / 4;
}

TEST_F(VideoRenderer, TheMapLeavesRoomForThePanel) {
  const RunFiles run = load_run_files(dir_.path());
  const FrameRenderer renderer(run);
  const auto [x0, y0] = renderer.to_pixel(run.scene().bounds_min);
  const auto [x1, y1] = renderer.to_pixel(run.scene().bounds_max);
  EXPECT_GT(x0, 0.0);
  EXPECT_LT(x1, 0.75 * renderer.width() + 1.0);  // the panel is the right quarter
  EXPECT_GT(y0, y1);                             // y up in the world, down on screen
  EXPECT_GT(y1, 0.0);
  EXPECT_LT(y0, renderer.height());
}

TEST_F(VideoRenderer, WritesAPng) {
  const RunFiles run = load_run_files(dir_.path());
  FrameRenderer renderer(run);
  renderer.render(1.0);
  const auto path = dir_.path() / "frame.png";
  renderer.write_png(path);
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  renderer.write_png("video_renderer_frame.png");  // the artifact
  EXPECT_THROW(renderer.write_png(dir_.path() / "no" / "such" / "dir.png"), Error);
}

TEST(VideoRenderSettings, FrameSizes) {
  EXPECT_EQ(parse_frame_size("1920x1080").width, 1920);
  EXPECT_EQ(parse_frame_size("1920x1080").height, 1080);
  for (const char* bad : {"1920", "x1080", "1920x", "1920x1080x", "19a0x1080", "-2x4", ""}) {
    EXPECT_THROW((void)parse_frame_size(bad), Error) << bad;
  }
  EXPECT_NO_THROW(RenderSettings{}.validate());
  const auto message = [](FrameSize size) {
    try {
      RenderSettings{.size = size}.validate();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(message({1281, 720}), ::testing::HasSubstr("1281x720: width must be even"));
  EXPECT_THAT(message({1280, 721}), ::testing::HasSubstr("height must be even"));
  EXPECT_THAT(message({100, 100}), ::testing::HasSubstr("must be between 320x240"));
}

}  // namespace
}  // namespace cbfstl::video

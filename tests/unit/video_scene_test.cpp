// Reading a run directory for the video: scene.json into the typed scene (io::Scene, the one
// the run writes from), the columns bound, and errors that name the file, the field and the
// value.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"
#include "cbfstl/io/outputs/trace_csv_reader.hpp"
#include "cbfstl/video/run_files.hpp"
#include "support/video_fixtures.hpp"
#include "video/layout.hpp"

namespace cbfstl::video {
namespace {

using io::parse_scene_json;
using io::Scene;
using ::testing::HasSubstr;
using Point = io::ScenePoint;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& scene_text) {
  try {
    (void)parse_scene_json(scene_text, "run/scene.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// "In view" includes the distance band whether or not the FOV constraint was on (the run
// measures the view either way, sim::user_view), so a disabled FOV still carries its band.
TEST(VideoScene, ADisabledFovKeepsTheViewsDistanceBand) {
  const Scene s = parse_scene_json(
      replaced(test::video_scene_json(), "\"enabled\": true", "\"enabled\": false"), "scene.json");
  EXPECT_FALSE(s.fov.enabled);
  EXPECT_TRUE(s.fov.distance_band);
  EXPECT_EQ(s.fov.max_distance, 3.0);
}

TEST(VideoScene, ReadsEveryField) {
  const Scene s = parse_scene_json(test::video_scene_json(), "scene.json");
  EXPECT_EQ(s.scenario, "video-fixture");
  ASSERT_EQ(s.walls.size(), 4u);
  EXPECT_EQ(s.walls[1].a, (Point{12, 0}));
  EXPECT_EQ(s.walls[1].b, (Point{12, 7}));
  ASSERT_EQ(s.discs.size(), 1u);
  EXPECT_EQ(s.discs[0].center, (Point{6, 3.2}));
  EXPECT_EQ(s.discs[0].radius, 0.5);
  ASSERT_EQ(s.polygons.size(), 1u);
  EXPECT_EQ(s.polygons[0].size(), 4u);
  ASSERT_EQ(s.places.size(), 1u);
  EXPECT_EQ(s.places[0].name, "Home");
  EXPECT_DOUBLE_EQ(s.places[0].theta, std::numbers::pi / 2);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.regions[0].name, "Zone");
  EXPECT_EQ(s.bounds_max, (Point{12, 7}));
  EXPECT_EQ(s.robot.model, "omni3");
  EXPECT_EQ(s.robot.radius, 0.3);
  EXPECT_EQ(s.robot.obstacle_margin, 0.1);
  EXPECT_EQ(s.robot.person_margin, 0.2);
  EXPECT_EQ(s.robot.max_speed, 2.5);
  EXPECT_EQ(s.user.radius, 0.25);
  EXPECT_EQ(s.user.detection_range, 3.0);
  EXPECT_TRUE(s.fov.enabled);
  EXPECT_DOUBLE_EQ(s.fov.bearing, std::numbers::pi);
  EXPECT_TRUE(s.fov.distance_band);
  EXPECT_EQ(s.fov.max_distance, 3.0);
  ASSERT_EQ(s.pedestrians.size(), 1u);
  EXPECT_EQ(s.pedestrians[0].name, "p0");
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(s.tasks[0].name, "reach");
  ASSERT_TRUE(s.tasks[0].window.has_value());
  EXPECT_EQ((*s.tasks[0].window)[1], 3.0);
  EXPECT_EQ(s.spec_start, 0.0);
  EXPECT_EQ(s.sim.dt, 0.1);
  EXPECT_EQ(s.sim.duration, 4.0);
  EXPECT_EQ(s.sim.seed, 1u);
  EXPECT_EQ(s.robot.wheel_limit, 30.0);
  EXPECT_EQ(s.robot.num_inputs, 3);
}

TEST(VideoScene, NullMeansNoneOrInfinite) {
  std::string text = test::video_scene_json();
  text = replaced(text, "\"max_speed\": 2.5", "\"max_speed\": null");
  text = replaced(text, "\"spec_start\": 0", "\"spec_start\": null");
  text = replaced(text, "\"window\": [0, 3]", "\"window\": null");
  const Scene s = parse_scene_json(text, "scene.json");
  EXPECT_FALSE(s.robot.max_speed.has_value());
  EXPECT_FALSE(s.spec_start.has_value());
  EXPECT_FALSE(s.tasks[0].window.has_value());
  // [1, null]: a window open to the end.
  ASSERT_TRUE(s.tasks[1].window.has_value());
  EXPECT_EQ((*s.tasks[1].window)[1], std::numeric_limits<double>::infinity());
}

TEST(VideoScene, DegenerateBoundsStillShowAnArea) {
  const std::string text =
      replaced(test::video_scene_json(), R"("bounds": {"min": [0, 0], "max": [12, 7]})",
               R"("bounds": {"min": [0, 0], "max": [0, 0]})");
  const Scene s = parse_scene_json(text, "scene.json");
  EXPECT_EQ(s.bounds_max, (Point{0, 0}));  // the scene keeps what the file says
  const internal::Layout layout = internal::compute_layout(s, 1280, 720);
  EXPECT_DOUBLE_EQ(layout.floor_max[0] - layout.floor_min[0], internal::kMinFloorExtent);
  EXPECT_DOUBLE_EQ(layout.floor_max[1] - layout.floor_min[1], internal::kMinFloorExtent);
  EXPECT_DOUBLE_EQ(layout.floor_min[0], -0.5 * internal::kMinFloorExtent);  // centred
}

TEST(VideoScene, ErrorsNameTheFileTheFieldAndTheValue) {
  const std::string good = test::video_scene_json();
  EXPECT_THAT(error_of(replaced(good, "\"radius\": 0.3,", "")),
              HasSubstr("run/scene.json: robot.radius: missing"));
  EXPECT_THAT(error_of(replaced(good, "\"radius\": 0.3,", "\"radius\": \"big\",")),
              HasSubstr("run/scene.json: robot.radius = \"big\": expected a number"));
  EXPECT_THAT(error_of(replaced(good, "\"radius\": 0.3,", "\"radius\": -1,")),
              HasSubstr("robot.radius = -1: must be > 0"));
  EXPECT_THAT(error_of(replaced(good, R"({"a": [12, 0], "b": [12, 7]})", R"({"a": [12, 0]})")),
              HasSubstr("run/scene.json: world.walls[1].b: missing"));
  EXPECT_THAT(error_of(replaced(good, "\"center\": [6, 3.2]", "\"center\": [6]")),
              HasSubstr("world.discs[0].center = [6]: expected [x, y]"));
  EXPECT_THAT(error_of(replaced(good, "\"enabled\": true", "\"enabled\": 1")),
              HasSubstr("fov.enabled = 1: expected true or false"));
  EXPECT_THAT(error_of(replaced(good, "\"window\": [0, 3]", "\"window\": [3, 0]")),
              HasSubstr("tasks[0].window: expected [a, b] with a <= b"));
  EXPECT_THAT(error_of(replaced(good, "cbfstl-scene/1", "cbfstl-scene/9")),
              HasSubstr("format = \"cbfstl-scene/9\": expected \"cbfstl-scene/1\""));
  EXPECT_THAT(error_of(replaced(good, "\"walls\": [", "\"walls\": {")),
              HasSubstr("run/scene.json: not valid JSON"));
  EXPECT_THAT(error_of("[1, 2]"),
              HasSubstr("run/scene.json: document = [1,2]: expected an object"));
}

TEST(VideoRunFiles, LoadsADirectoryAndBindsTheColumns) {
  const test::ScratchDir dir;
  test::write_video_fixture(dir.path());
  const RunFiles run = load_run_files(dir.path());
  EXPECT_DOUBLE_EQ(run.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(run.end_time(), test::VideoFixture::kDuration);
  const RunSignals& s = run.signals();
  ASSERT_EQ(s.tasks.size(), 2u);
  ASSERT_EQ(s.pedestrians.size(), 1u);
  EXPECT_DOUBLE_EQ(s.robot_x[10], test::VideoFixture::robot_x(1.0));
  EXPECT_EQ(s.pedestrians[0].present[0], 0.0);
  EXPECT_EQ(s.pedestrians[0].present[10], 1.0);
  EXPECT_EQ(s.tasks[0].done.back(), 1.0);
}

TEST(VideoRunFiles, MovingKeepsTheColumnsValid) {
  const test::ScratchDir dir;
  test::write_video_fixture(dir.path());
  RunFiles first = load_run_files(dir.path());
  const double* data = first.signals().robot_x.data();
  const RunFiles moved = std::move(first);
  EXPECT_EQ(moved.signals().robot_x.data(), data);
  EXPECT_DOUBLE_EQ(moved.signals().robot_x[0], 1.0);
}

TEST(VideoRunFiles, AMissingColumnNamesTheFileAndTheColumn) {
  const Scene scene = parse_scene_json(test::video_scene_json(), "scene.json");
  const std::string trace = replaced(test::video_trace_csv(), "fov.h1", "fov.hx");
  try {
    const RunFiles run(scene, io::parse_trace_csv(trace, "run/trace.csv"),
                       io::parse_trace_csv(test::video_people_csv(), "run/people.csv"),
                       "run/trace.csv", "run/people.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run/trace.csv: no column 'fov.h1'"));
  }
  const std::string people = replaced(test::video_people_csv(), "p0.present", "p0.here");
  try {
    const RunFiles run(scene, io::parse_trace_csv(test::video_trace_csv(), "run/trace.csv"),
                       io::parse_trace_csv(people, "run/people.csv"), "run/trace.csv",
                       "run/people.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run/people.csv: no column 'p0.present'"));
  }
}

TEST(VideoRunFiles, ATaskOfTheSceneNeedsItsColumns) {
  const std::string text =
      replaced(test::video_scene_json(), "\"name\": \"stay\"", "\"name\": \"other\"");
  try {
    const RunFiles run(parse_scene_json(text, "scene.json"),
                       io::parse_trace_csv(test::video_trace_csv(), "run/trace.csv"),
                       io::parse_trace_csv(test::video_people_csv(), "run/people.csv"),
                       "run/trace.csv", "run/people.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run/trace.csv: no column 'task.other.active'"));
  }
}

TEST(VideoRunFiles, AMissingFileIsNamed) {
  const test::ScratchDir dir;
  test::write_video_fixture(dir.path());
  std::filesystem::remove(dir.path() / "people.csv");
  try {
    (void)load_run_files(dir.path());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("people.csv"));
  }
}

}  // namespace
}  // namespace cbfstl::video

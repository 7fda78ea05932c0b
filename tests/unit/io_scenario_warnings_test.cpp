// Scenario warnings (Scenario::warnings, printed by `cbfstl validate` and `cbfstl run`): each
// names FILE:LINE:COL, the field and the value, worked out by hand for one bad value, and the
// same file with a good value warns about nothing. Also the two loader rules the warnings
// come with: sampling_period as written (0 included), and the 0-byte file.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cbfstl/io/scenario/scenario.hpp"

namespace cbfstl::io {
namespace {

using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::StartsWith;

std::vector<std::string> warnings_of(std::string_view text) {
  return load_scenario_text(text, "test.yaml").warnings;
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("cbfstl_io_scenario_warnings_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path write(const std::string& name, std::string_view text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

TEST(IoScenarioWarnings, AnEmptyScenarioAndTheShippedOnesWarnAboutNothing) {
  EXPECT_THAT(warnings_of(""), IsEmpty());
  const std::filesystem::path dir = std::filesystem::path(CBFSTL_SOURCE_DIR) / "scenarios";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_THAT(load_scenario(entry.path()).warnings, IsEmpty()) << entry.path();
  }
}

TEST(IoScenarioWarnings, TheRobotStartingInAnObstacle) {
  const std::string world = "world: {discs: [{center: [0, 0], radius: 0.5}]}\n";
  // Centre inside the disc.
  EXPECT_THAT(warnings_of(world + "robot: {initial: [0.2, 0, 0]}\n"),
              ElementsAre("test.yaml:2:18: robot.initial = (0.2, 0): the robot starts with its "
                          "centre inside world.discs[0]: the run starts in collision"));
  // 0.2 m from the surface: the 0.3 m body overlaps it.
  EXPECT_THAT(warnings_of(world + "robot: {initial: [0.7, 0, 0]}\n"),
              ElementsAre("test.yaml:2:18: robot.initial = (0.7, 0): the robot starts 0.2 m from "
                          "world.discs[0], less than its radius 0.3 m "
                          "(controller.robot_radius): the run starts in collision"));
  // 0.35 m: clear of the body, inside radius + safety margin (0.3 + 0.1).
  EXPECT_THAT(warnings_of(world + "robot: {initial: [0.85, 0, 0]}\n"),
              ElementsAre(StartsWith("test.yaml:2:18: robot.initial = (0.85, 0): the robot "
                                     "starts 0.35 m from world.discs[0], within its radius + "
                                     "safety margin 0.4 m (controller.robot_radius + "
                                     "controller.obstacles.safety_margin): the obstacle barrier "
                                     "starts negative")));
  EXPECT_THAT(warnings_of(world + "robot: {initial: [0.95, 0, 0]}\n"), IsEmpty());
  // Walls and polygons too; the default pose (the origin) is reported at the file.
  EXPECT_THAT(warnings_of("world: {walls: [[[-5, 3], [5, 3]], [[-1, 0.1], [1, 0.1]]]}\n"),
              ElementsAre("test.yaml: robot.initial = (0, 0): the robot starts 0.1 m from "
                          "world.walls[1], less than its radius 0.3 m "
                          "(controller.robot_radius): the run starts in collision"));
  EXPECT_THAT(warnings_of("world: {polygons: [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]}\n"),
              ElementsAre(StartsWith("test.yaml: robot.initial = (0, 0): the robot starts with "
                                     "its centre inside world.polygons[0]")));
}

TEST(IoScenarioWarnings, TheRobotStartingOnTheUser) {
  // Behind the robot, where the default field of view looks; 0.3 m is also nearer than its
  // distance band, which the next test covers.
  EXPECT_THAT(warnings_of("user: {initial: [-0.3, 0]}\n"),
              ElementsAre("test.yaml:1:17: user.initial = (-0.3, 0): the user starts 0.3 m from "
                          "the robot's centre, closer than the robot's and the user's radii 0.3 + "
                          "0.25 m (controller.robot_radius + user.follower.radius): the run starts "
                          "with the robot on the user",
                          StartsWith("test.yaml:1:17: user.initial = (-0.3, 0): the user starts "
                                     "outside the robot's field of view")));
  EXPECT_THAT(warnings_of("user: {initial: [-0.7, 0]}\n"), IsEmpty());
}

TEST(IoScenarioWarnings, TheUserStartingOutOfView) {
  // The default view: behind the robot (bearing 180 deg, 90 deg wide), 0.6 to 3 m away; the
  // user detected within 3 m. In front of the robot: outside the sector.
  EXPECT_THAT(
      warnings_of("user: {initial: [1.5, 0]}\n"),
      ElementsAre("test.yaml:1:17: user.initial = (1.5, 0): the user starts outside the "
                  "robot's field of view, at bearing 0 deg in the robot's frame, outside "
                  "the sector 180 +- 45 deg (controller.fov.bearing, controller.fov.width): "
                  "the FOV rows start violated and the run starts relaxed until the robot "
                  "has the user in view"));
  // The same place seen by a robot turned round is in view; 0.58 m behind is too close.
  EXPECT_THAT(warnings_of("robot: {initial: [0, 0, 180 deg]}\nuser: {initial: [1.5, 0]}\n"),
              IsEmpty());
  EXPECT_THAT(warnings_of("user: {initial: [-0.58, 0]}\n"),
              ElementsAre(EndsWith("the user starts outside the robot's field of view, 0.58 m "
                                   "from the robot, nearer than controller.fov.min_distance 0.6 "
                                   "m: the FOV rows start violated and the run starts relaxed "
                                   "until the robot has the user in view")));
  // Beyond the band but detected (a longer detection range).
  EXPECT_THAT(
      warnings_of("user: {initial: [-3.5, 0], detection: {range: 4}}\n"),
      ElementsAre(HasSubstr("3.5 m from the robot, beyond controller.fov.max_distance 3 m")));
  // Not detected at the start (beyond the range), or no FOV rows: nothing to say.
  EXPECT_THAT(warnings_of("user: {initial: [5, 0]}\n"), IsEmpty());
  // Nor outside the detection sensor's sector (sim::Detector decides, as in the run).
  EXPECT_THAT(warnings_of("user: {initial: [1.5, 0], detection: {use_sector: true, "
                          "sector_bearing: 180 deg}}\n"),
              IsEmpty());
  EXPECT_THAT(warnings_of("user: {initial: [1.5, 0]}\ncontroller: {enable_fov: false}\n"),
              IsEmpty());
}

TEST(IoScenarioWarnings, ASelfIntersectingRegion) {
  EXPECT_THAT(warnings_of("world: {regions: {Bow: [[0, 0], [2, 2], [2, 0], [0, 2]]}}\n"),
              ElementsAre(StartsWith("test.yaml:1:24: world.regions.Bow = [...]: edges 0-1 and "
                                     "2-3 cross or touch: not a simple polygon")));
  EXPECT_THAT(warnings_of("world: {regions: {Back: [[0, 0], [2, 0], [1, 0], [1, 1]]}}\n"),
              ElementsAre(StartsWith("test.yaml:1:25: world.regions.Back = [...]: edges 0-1 and "
                                     "1-2 fold back along each other")));
  // A concave (L-shaped) region and a triangle are simple.
  EXPECT_THAT(
      warnings_of("world: {regions: {L: [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]}}\n"),
      IsEmpty());
  EXPECT_THAT(warnings_of("world: {regions: {T: [[0, 0], [1, 0], [0, 1]]}}\n"), IsEmpty());
}

TEST(IoScenarioWarnings, AnAngleBeyondATurnIsReadAsRadiansAndSaysSo) {
  TempDir dir;
  dir.write("walk.txt", "0 1 5 5\n10 1 6 5\n");
  const std::string scenario = "pedestrians:\n  tracks:\n    - {file: walk.txt, rotation: 90}\n";
  const Scenario s = load_scenario(dir.write("s.yaml", scenario));
  EXPECT_EQ(s.track_sources.at(0).settings.rotation, 90.0);  // radians, as documented
  EXPECT_THAT(s.warnings,
              ElementsAre(::testing::EndsWith(
                  "s.yaml:3:34: pedestrians.tracks[0].rotation = 90: read as radians (a number is "
                  "radians; this is 5157 deg, more than a turn); write '90 deg' if degrees are "
                  "meant")));
  EXPECT_THAT(load_scenario(dir.write("deg.yaml",
                                      "pedestrians:\n  tracks:\n    - {file: walk.txt, "
                                      "rotation: 90 deg}\n"))
                  .warnings,
              IsEmpty());
  EXPECT_THAT(warnings_of("robot: {initial: [0, 0, -7]}\n"),
              ElementsAre(StartsWith("test.yaml:1:25: robot.initial[2] = -7: read as radians")));
  EXPECT_THAT(warnings_of("robot: {initial: [0, 0, 6.28]}\n"), IsEmpty());
}

TEST(IoScenarioWarnings, ATrackWindowWithNobodyInIt) {
  TempDir dir;
  // One person seen from file time 0 to 0.4 s (frames 0 and 10 at 0.04 s).
  dir.write("walk.txt", "0 1 5 5\n10 1 6 5\n");
  const Scenario empty_window = load_scenario(dir.write(
      "window.yaml", "pedestrians:\n  tracks:\n    - {file: walk.txt, window_start: 100}\n"));
  EXPECT_EQ(empty_window.crowd.size(), 0);
  EXPECT_THAT(empty_window.warnings,
              ElementsAre(::testing::EndsWith(
                  "window.yaml:3:38: pedestrians.tracks[0].window_start = 100: nobody in the "
                  "window [100, inf] s of file time (frame_id * frame_period): the file's 1 "
                  "person is seen from 0 s to 0.4 s")));
  // In the window, but shifted past the run's end.
  const Scenario late = load_scenario(dir.write(
      "late.yaml",
      "pedestrians:\n  tracks:\n    - {file: walk.txt, time_offset: 40}\nsim: {duration: 30}\n"));
  ASSERT_EQ(late.warnings.size(), 1u);
  EXPECT_THAT(late.warnings.at(0),
              ::testing::HasSubstr(
                  "late.yaml:3:37: pedestrians.tracks[0].time_offset = 40: its 1 person is "
                  "present from t = 40 s to 40.4 s, after the run ends at t = 30 s "
                  "(sim.duration): nobody from this file appears"));
  // An empty file.
  dir.write("nobody.txt", "# no one\n");
  EXPECT_THAT(
      load_scenario(dir.write("nobody.yaml", "pedestrians:\n  tracks:\n    - {file: nobody.txt}\n"))
          .warnings,
      ElementsAre(::testing::HasSubstr("pedestrians.tracks[0].file = ")));
  EXPECT_THAT(
      load_scenario(dir.write("ok.yaml", "pedestrians:\n  tracks:\n    - {file: walk.txt}\n"))
          .warnings,
      IsEmpty());
}

TEST(IoScenarioWarnings, SamplingPeriodIsTheHoldPeriodUnlessWrittenAndZeroIsHonoured) {
  EXPECT_EQ(load_scenario_text("", "test.yaml").controller.sampling_period, 0.02);
  EXPECT_EQ(load_scenario_text("sim: {period: 0.05}\n", "test.yaml").controller.sampling_period,
            0.05);
  // Written: as written, 0 (the paper's continuous-time rows) too.
  const Scenario zero =
      load_scenario_text("controller: {sampling_period: 0}\nsim: {period: 0.05}\n", "test.yaml");
  EXPECT_EQ(zero.controller.sampling_period, 0.0);
  EXPECT_THAT(zero.warnings, IsEmpty());
  EXPECT_THAT(warnings_of("controller: {sampling_period: 0.01}\n"),
              ElementsAre(StartsWith("test.yaml:1:31: controller.sampling_period = 0.01: shorter "
                                     "than the hold period sim.period = 0.02 s")));
  EXPECT_THAT(warnings_of("controller: {sampling_period: 0.04}\n"), IsEmpty());
}

TEST(IoScenarioWarnings, AZeroByteFileIsTheEmptyScenario) {
  TempDir dir;
  const Scenario s = load_scenario(dir.write("blank.yaml", ""));
  EXPECT_EQ(s.name, "blank");
  EXPECT_EQ(s.crowd.size(), 0);
  EXPECT_THAT(s.warnings, IsEmpty());
  // And a file may extend it.
  const Scenario child = load_scenario(dir.write("child.yaml", "extends: blank.yaml\nname: c\n"));
  EXPECT_EQ(child.name, "c");
}

}  // namespace
}  // namespace cbfstl::io

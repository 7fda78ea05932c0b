// scene.json: the world's geometry, names, the robot's and the user's sizes and margins, the
// FOV sector, pedestrians and tasks as the run used them, the bounds of everything that moved,
// and null for non-finite numbers; and read back into the same typed scene.

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/scene_json.hpp"

namespace cbfstl::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Scenario small_scenario() {
  Scenario s;
  s.name = "small";
  const std::vector<Eigen::Vector2d> box = {{0, 0}, {10, 0}, {10, 6}, {0, 6}};
  s.world.add_wall(box);
  s.world.add_disc({{4.0, 3.0}, 0.5});
  s.world.add_polygon({{{6, 1}, {7, 1}, {7, 2}, {6, 2}}});
  s.world.add_place("Home", {1.0, 2.0, 0.5});
  s.world.add_region("Zone", {{{2, 2}, {3, 2}, {3, 3}}});
  sim::ScriptedPedestrianSettings walker;
  walker.radius = 0.3;
  walker.waypoints = {{{12.0, 1.0}, 1.0}, {{12.0, 4.0}, 1.0}};  // outside the walls
  s.crowd = sim::Crowd({sim::ScriptedPedestrian(walker)}, {});
  s.user.detection.range = 2.5;
  return s;
}

SceneInput input_for(const Scenario& scenario) {
  SceneInput in;
  in.scenario = &scenario;
  in.runner.period = 0.05;
  in.runner.duration = 2.0;
  in.runner.seed = 9;
  in.controller = scenario.controller;
  in.controller.max_speed = 0.8;
  in.tasks = {{"reach", "eventually[0,5] (x > 1)", std::array<double, 2>{0.0, 5.0}},
              {"stay", "always (x > 0)", std::array<double, 2>{2.0, kInf}}};
  in.spec_start = 0.5;
  return in;
}

sim::Trace robot_path() {
  sim::Trace trace(3);
  for (std::size_t k = 0; k < 3; ++k) {
    trace[k].time = 0.05 * static_cast<double>(k);
    trace[k].robot = model::State(1.0 + static_cast<double>(k), -2.0, 0.0);  // below the walls
    trace[k].user_position = {0.5, 1.0};
  }
  return trace;
}

TEST(IoSceneJson, DescribesTheWorld) {
  const Scenario scenario = small_scenario();
  const auto scene =
      nlohmann::json::parse(scene_json(make_scene(input_for(scenario), robot_path())));
  EXPECT_EQ(scene["format"], "cbfstl-scene/1");
  EXPECT_EQ(scene["scenario"], "small");
  const auto& world = scene["world"];
  ASSERT_EQ(world["walls"].size(), 3u);  // a polyline of four points: three segments
  EXPECT_EQ(world["walls"][0]["a"], nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(world["walls"][0]["b"], nlohmann::json::array({10.0, 0.0}));
  ASSERT_EQ(world["discs"].size(), 1u);
  EXPECT_EQ(world["discs"][0]["radius"], 0.5);
  ASSERT_EQ(world["polygons"].size(), 1u);
  EXPECT_EQ(world["polygons"][0].size(), 4u);
  ASSERT_EQ(world["places"].size(), 1u);
  EXPECT_EQ(world["places"][0]["name"], "Home");
  EXPECT_EQ(world["places"][0]["theta"], 0.5);
  ASSERT_EQ(world["regions"].size(), 1u);
  EXPECT_EQ(world["regions"][0]["name"], "Zone");
  EXPECT_EQ(world["regions"][0]["vertices"].size(), 3u);
}

TEST(IoSceneJson, BoundsHoldTheGeometryAndEverythingThatMoved) {
  const Scenario scenario = small_scenario();
  const auto scene =
      nlohmann::json::parse(scene_json(make_scene(input_for(scenario), robot_path())));
  const auto& bounds = scene["world"]["bounds"];
  // Robot (radius 0.3) down to y = -2.3; the walker (radius 0.3) out to x = 12.3; walls to y = 6.
  EXPECT_NEAR(bounds["min"][0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(bounds["min"][1].get<double>(), -2.3, 1e-12);
  EXPECT_NEAR(bounds["max"][0].get<double>(), 12.3, 1e-12);
  EXPECT_NEAR(bounds["max"][1].get<double>(), 6.0, 1e-12);
}

TEST(IoSceneJson, RobotUserFovPedestriansTasksAndSim) {
  Scenario scenario = small_scenario();
  // Not the defaults: the scene must read the robot's and the user's one radius.
  scenario.controller.robot_radius = 0.35;
  scenario.user.follower.radius = 0.3;
  const auto scene =
      nlohmann::json::parse(scene_json(make_scene(input_for(scenario), robot_path())));
  const auto& robot = scene["robot"];
  EXPECT_EQ(robot["model"], "omni3");
  EXPECT_EQ(robot["radius"], 0.35);
  EXPECT_EQ(robot["obstacle_margin"], scenario.controller.obstacles.safety_margin);
  EXPECT_EQ(robot["person_margin"], scenario.controller.people.safety_margin);
  EXPECT_EQ(robot["max_speed"], 0.8);  // the run's settings, not the scenario's
  EXPECT_EQ(robot["wheel_limit"], scenario.robot.omni3.max_wheel_speed);
  EXPECT_EQ(robot["num_inputs"], 3);
  EXPECT_EQ(scene["user"]["radius"], 0.3);
  EXPECT_EQ(scene["user"]["detection_range"], 2.5);
  const auto& fov = scene["fov"];
  EXPECT_EQ(fov["enabled"], true);
  EXPECT_EQ(fov["width"], scenario.controller.fov.width);
  EXPECT_EQ(fov["bearing"], scenario.controller.fov.bearing);
  EXPECT_EQ(fov["distance_band"], true);
  EXPECT_EQ(fov["min_distance"], scenario.controller.fov.min_distance);
  EXPECT_EQ(fov["max_distance"], scenario.controller.fov.max_distance);
  ASSERT_EQ(scene["pedestrians"].size(), 1u);
  EXPECT_EQ(scene["pedestrians"][0]["name"], "p0");
  EXPECT_EQ(scene["pedestrians"][0]["radius"], 0.3);
  ASSERT_EQ(scene["tasks"].size(), 2u);
  EXPECT_EQ(scene["tasks"][0]["name"], "reach");
  EXPECT_EQ(scene["tasks"][0]["text"], "eventually[0,5] (x > 1)");
  EXPECT_EQ(scene["tasks"][0]["window"], nlohmann::json::array({0.0, 5.0}));
  // An open window's end is infinite: null.
  EXPECT_EQ(scene["tasks"][1]["window"][0], 2.0);
  EXPECT_TRUE(scene["tasks"][1]["window"][1].is_null());
  EXPECT_EQ(scene["spec_start"], 0.5);
  EXPECT_EQ(scene["sim"]["dt"], 0.05);
  EXPECT_EQ(scene["sim"]["duration"], 2.0);
  EXPECT_EQ(scene["sim"]["seed"], 9);
}

TEST(IoSceneJson, AbsentValuesAreNull) {
  Scenario scenario = small_scenario();
  scenario.robot.model = RobotModelKind::kSingleIntegrator;
  SceneInput in = input_for(scenario);
  in.spec_start.reset();  // never detected
  in.tasks = {{"free", "always (x > 0)", std::nullopt}};
  const auto scene = nlohmann::json::parse(scene_json(make_scene(in, {})));
  EXPECT_TRUE(scene["spec_start"].is_null());
  EXPECT_TRUE(scene["robot"]["wheel_limit"].is_null());
  EXPECT_EQ(scene["robot"]["model"], "single_integrator");
  EXPECT_TRUE(scene["tasks"][0]["window"].is_null());
}

TEST(IoSceneJson, AnEmptyWorldHasZeroBoundsAndNoScenarioIsAnError) {
  Scenario empty;
  SceneInput in;
  in.scenario = &empty;
  const auto scene = nlohmann::json::parse(scene_json(make_scene(in, {})));
  EXPECT_EQ(scene["world"]["bounds"]["min"], nlohmann::json::array({0, 0}));
  EXPECT_TRUE(scene["pedestrians"].empty());
  EXPECT_THROW((void)make_scene(SceneInput{}, {}), Error);
}

// The typed scene survives its file: every field the writer writes reads back equal (Scene's
// operator== compares them all), with none values and an open window among them.
TEST(IoSceneJson, ReadsBackIntoTheSameScene) {
  Scenario scenario = small_scenario();
  scenario.controller.max_speed = kInf;  // no cap: none
  SceneInput in = input_for(scenario);
  in.controller.max_speed = kInf;
  const Scene written = make_scene(in, robot_path());
  ASSERT_FALSE(written.robot.max_speed.has_value());
  ASSERT_EQ((*written.tasks[1].window)[1], kInf);
  const Scene read = parse_scene_json(scene_json(written), "scene.json");
  EXPECT_EQ(read, written);
  EXPECT_EQ(read.sim.seed, 9u);
  EXPECT_EQ(read.robot.num_inputs, 3);

  in.spec_start.reset();
  scenario.robot.model = RobotModelKind::kSingleIntegrator;
  const Scene bare = make_scene(in, {});
  EXPECT_EQ(parse_scene_json(scene_json(bare), "scene.json"), bare);
}

}  // namespace
}  // namespace cbfstl::io

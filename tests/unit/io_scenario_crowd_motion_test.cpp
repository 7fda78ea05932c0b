// pedestrians.model and its settings in a scenario: defaults, keys, errors at the value, and
// run_scenario moving the crowd by the chosen model.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"

namespace cbfstl::io {
namespace {

std::string error_of(std::string_view text) {
  try {
    (void)load_scenario_text(text, "test.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(IoScenarioCrowdMotion, DefaultsAreReplayAndTheSettingsStructs) {
  const Scenario s = load_scenario_text("name: x\n", "test.yaml");
  EXPECT_EQ(s.crowd_motion.model, sim::PedestrianModel::kReplay);
  EXPECT_EQ(s.crowd_motion.social_force.tau, sim::SocialForceSettings{}.tau);
  EXPECT_EQ(s.crowd_motion.social_force.tau, 0.54);
  EXPECT_TRUE(s.crowd_motion.social_force.robot_visible);
  EXPECT_EQ(s.crowd_motion.reactive_replay.return_time, 2.0);
}

TEST(IoScenarioCrowdMotion, KeysSetTheirFields) {
  const Scenario s = load_scenario_text(
      "pedestrians:\n"
      "  model: social_force\n"
      "  social_force: {robot_visible: false, user_visible: false, tau: 0.4, strength: 3,\n"
      "                 gamma: 0.3, lambda: 1.5, n: 2.5, n_prime: 3.5, wall_strength: 40,\n"
      "                 wall_range: 0.3, body_stiffness: 1000, max_speed_factor: 1.5,\n"
      "                 cutoff_distance: 4, arrival_distance: 0.5, track_end_slack: 3}\n"
      "  reactive_replay: {return_time: 3}\n",
      "test.yaml");
  const sim::SocialForceSettings& f = s.crowd_motion.social_force;
  EXPECT_EQ(s.crowd_motion.model, sim::PedestrianModel::kSocialForce);
  EXPECT_FALSE(f.robot_visible);
  EXPECT_FALSE(f.user_visible);
  EXPECT_EQ(f.tau, 0.4);
  EXPECT_EQ(f.strength, 3.0);
  EXPECT_EQ(f.gamma, 0.3);
  EXPECT_EQ(f.lambda, 1.5);
  EXPECT_EQ(f.n, 2.5);
  EXPECT_EQ(f.n_prime, 3.5);
  EXPECT_EQ(f.wall_strength, 40.0);
  EXPECT_EQ(f.wall_range, 0.3);
  EXPECT_EQ(f.body_stiffness, 1000.0);
  EXPECT_EQ(f.max_speed_factor, 1.5);
  EXPECT_EQ(f.cutoff_distance, 4.0);
  EXPECT_EQ(f.arrival_distance, 0.5);
  EXPECT_EQ(f.track_end_slack, 3.0);
  EXPECT_EQ(s.crowd_motion.reactive_replay.return_time, 3.0);
  EXPECT_EQ(
      load_scenario_text("pedestrians: {model: reactive_replay}", "t.yaml").crowd_motion.model,
      sim::PedestrianModel::kReactiveReplay);
}

TEST(IoScenarioCrowdMotion, NoneLeavesThePeopleOutButChecksThem) {
  const std::string people =
      "pedestrians:\n"
      "  scripted: [{waypoints: [[0, 1], [4, 1]], speed: 1}]\n";
  EXPECT_EQ(load_scenario_text(people, "t.yaml").crowd.size(), 1u);
  const Scenario none = load_scenario_text(people + "  model: none\n", "t.yaml");
  EXPECT_EQ(none.crowd_motion.model, sim::PedestrianModel::kNone);
  EXPECT_EQ(none.crowd.size(), 0u);
  // Left out, not unread: a bad entry is the same error as with the other models.
  const std::string bad = "pedestrians:\n  scripted: [{waypoints: [[0, 1], [2, 1]], speed: -1}]\n";
  EXPECT_EQ(error_of(bad + "  model: none\n"),
            "test.yaml:2:51: pedestrians.scripted[0].speed = -1: must be > 0");
  EXPECT_EQ(error_of(bad + "  model: none\n"), error_of(bad));
}

TEST(IoScenarioCrowdMotion, ErrorsNameTheFileTheFieldAndTheValue) {
  EXPECT_EQ(error_of("pedestrians:\n  social_force: {tau: 0}\n"),
            "test.yaml:2:23: pedestrians.social_force.tau = 0: must be > 0");
  EXPECT_EQ(error_of("pedestrians:\n  reactive_replay:\n    return_time: -2\n"),
            "test.yaml:3:18: pedestrians.reactive_replay.return_time = -2: must be > 0");
  EXPECT_EQ(error_of("pedestrians:\n  social_force: {robot_visibel: false}\n"),
            "test.yaml:2:18: pedestrians.social_force.robot_visibel: unknown key (did you mean "
            "'robot_visible'?)");
  EXPECT_EQ(error_of("pedestrians: {modle: replay}\n"),
            "test.yaml:1:15: pedestrians.modle: unknown key (did you mean 'model'?)");
  EXPECT_THAT(error_of("pedestrians: {model: social}\n"),
              ::testing::AllOf(::testing::StartsWith("test.yaml:1:22: pedestrians.model = social"),
                               ::testing::HasSubstr("social_force")));
  EXPECT_THAT(error_of("pedestrians: {social_force: {robot_visible: 2}}\n"),
              ::testing::StartsWith("test.yaml:1:45: pedestrians.social_force.robot_visible = 2"));
}

// A robot standing at the origin (no specification), its user behind it, and two people
// walking through both of them.
constexpr const char* kCrossing =
    "sim: {duration: 8}\n"
    "pedestrians:\n"
    "  scripted:\n"
    "    - {waypoints: [[-6, 0.1], [6, 0.1]], speed: 1.2}\n"
    "    - {waypoints: [[6, -0.1], [-6, -0.1]], speed: 1.0, start_time: 1}\n";

class RunCrowdMotion : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / "cbfstl-crowd-motion-test";
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  RunOutcome run(const std::string& extra) {
    const Scenario scenario = load_scenario_text(std::string(kCrossing) + extra, "crossing.yaml");
    RunOptions options;
    options.out_dir = dir_;
    options.step_time_column = false;
    return run_scenario(scenario, options);
  }
  std::filesystem::path dir_;
};

TEST_F(RunCrowdMotion, SocialForcePeopleDifferFromReplayAndStayFinite) {
  const RunOutcome replay = run("");
  const RunOutcome explicit_replay = run("  model: replay\n  social_force: {tau: 0.3}\n");
  const RunOutcome reacting = run("  model: social_force\n");
  const stl::Trace& a = replay.data.people;
  const stl::Trace& b = reacting.data.people;
  ASSERT_EQ(a.names(), b.names());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  double largest_difference = 0.0;
  for (std::size_t c = 0; c < a.names().size(); ++c) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_TRUE(std::isfinite(b.column(c)[k])) << b.names()[c] << " at row " << k;
      largest_difference = std::max(largest_difference, std::abs(a.column(c)[k] - b.column(c)[k]));
      // model: replay is the default, bit for bit.
      ASSERT_EQ(a.column(c)[k], explicit_replay.data.people.column(c)[k]);
    }
  }
  EXPECT_GT(largest_difference, 0.2);  // they stepped aside for the robot and the user
  // The metrics read the people the run saw.
  EXPECT_TRUE(std::isfinite(reacting.summary.metrics.min_pedestrian_clearance));
  EXPECT_NE(reacting.summary.metrics.min_pedestrian_clearance,
            replay.summary.metrics.min_pedestrian_clearance);
}

TEST_F(RunCrowdMotion, NoneRunsTheScenarioWithoutItsPeople) {
  const RunOutcome none = run("  model: none\n");
  EXPECT_TRUE(none.data.people.names().empty()) << "people.csv: no pedestrian columns";
  EXPECT_EQ(none.summary.metrics.min_pedestrian_clearance, std::numeric_limits<double>::infinity());
  EXPECT_LT(run("").summary.metrics.min_pedestrian_clearance, 1.0);  // they walk through
}

}  // namespace
}  // namespace cbfstl::io

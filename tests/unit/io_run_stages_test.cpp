// The stages of io::run_scenario (io/run/run_stages.hpp): every consumer of the robot's and the
// user's radius in a run reads the one value, and the stages compose to run_scenario.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario.hpp"
#include "io/run/run_stages.hpp"

namespace cbfstl::io {
namespace {

// Margins 0 and no sampled-data margin, so that each barrier is the bare clearance form. At
// the start: the disc's surface is 1 - 0.2 = 0.8 m from the robot's centre, the standing
// pedestrian's 0.67 - 0.25 = R and the user's 0.73 - 0.31 = R, with R = 0.42 (not defaults).
constexpr const char* kTouching = R"(
world: {discs: [{center: [1, 0], radius: 0.2}]}
robot: {initial: [0, 0, 0]}
user: {initial: [-0.73, 0, 0], follower: {radius: 0.31}}
pedestrians: {scripted: [{position: [0, 0.67], velocity: [0, 0]}]}
controller:
  robot_radius: 0.42
  sampling_period: 0
  obstacles: {safety_margin: 0}
  people: {safety_margin: 0}
sim: {duration: 0}
)";

TEST(IoRunStages, EveryConsumerReadsTheOneRobotAndUserRadius) {
  const Scenario scenario = load_scenario_text(kTouching, "touching.yaml");
  RunOptions options;
  const auto built = internal::build_run(scenario, options);
  internal::SimulatedRun simulated = internal::simulate_run(*built);
  ASSERT_EQ(simulated.trace.size(), 1u);
  const auto barrier = [&](control::TermKind kind) {
    return simulated.trace[0].min_barrier[static_cast<std::size_t>(kind)];
  };
  // The controller's rows: obstacle h = 0.8 - R; people (the pedestrian and the user) on zero.
  const double obstacle_row = barrier(control::TermKind::kObstacles);
  EXPECT_NEAR(obstacle_row, 0.8 - 0.42, 1e-12);
  EXPECT_NEAR(barrier(control::TermKind::kPeople), 0.0, 1e-12);

  const internal::EvaluatedRun evaluated =
      internal::evaluate_run(*built, std::move(simulated), options);
  // The analysis measures with the same bodies: the obstacle clearance is the obstacle row's
  // value, the pedestrian and the user touch.
  const sim::Metrics& m = evaluated.outcome.summary.metrics;
  EXPECT_NEAR(m.min_obstacle_clearance, obstacle_row, 1e-12);
  EXPECT_NEAR(m.min_pedestrian_clearance, 0.0, 1e-12);
  EXPECT_NEAR(m.min_user_clearance, 0.0, 1e-12);
  EXPECT_EQ(evaluated.metrics.robot_radius, 0.42);
  EXPECT_EQ(evaluated.metrics.user_radius, 0.31);
  // And so do the viewers.
  EXPECT_EQ(evaluated.outcome.data.scene.robot.radius, 0.42);
  EXPECT_EQ(evaluated.outcome.data.scene.user.radius, 0.31);
}

TEST(IoRunStages, WritingIsJobsGivenToTheCallersRunner) {
  const Scenario scenario = load_scenario_text(kTouching, "touching.yaml");
  RunOptions options;
  options.out_dir = ::testing::TempDir() + "/io_run_stages_jobs";
  std::size_t jobs_seen = 0;
  options.extra_output = [](const RunData&) {};
  options.run_jobs = [&](std::span<const std::function<void()>> jobs) {
    jobs_seen = jobs.size();
    internal::run_jobs_in_order(jobs);
  };
  const RunOutcome outcome = run_scenario(scenario, options);
  EXPECT_EQ(jobs_seen, 4u);  // trace.csv, people.csv, the JSON files, extra_output
  EXPECT_EQ(outcome.written.size(), 5u);
  for (const auto& path : outcome.written) EXPECT_TRUE(std::filesystem::exists(path)) << path;
}

TEST(IoRunStages, InOrderRunsEveryJobThenRethrowsTheFirstFailure) {
  std::vector<int> ran;
  const std::vector<std::function<void()>> jobs{
      [&] { ran.push_back(0); }, [&] { ran.push_back(1), throw Error("first"); },
      [&] { ran.push_back(2), throw Error("second"); }, [&] { ran.push_back(3); }};
  try {
    internal::run_jobs_in_order(jobs);
    ADD_FAILURE() << "no failure rethrown";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "first");
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace cbfstl::io

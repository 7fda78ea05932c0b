// sim::SpecMission in the simulator: Omni3 with the FOV constraint and a following user; the
// specification clock starts at detection. Checks on the recorded trace: the offline
// monitor's robustness of the specification over the spec clock is >= r - 1e-6; B >= -1e-6
// at every step whose STL row needed no slack (<= 1e-9), and no step needed STL slack; the
// task entries (active, gamma, robustness, done) follow the tasks.

#include <gtest/gtest.h>

#include <cmath>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/sim/runner.hpp"
#include "cbfstl/sim/spec_mission.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "support/stl_barrier_fixtures.hpp"

namespace cbfstl::sim {
namespace {

TEST(StlClosedLoopMission, SequenceAfterDetectionIsSatisfied) {
  const stl::Specification spec = stl::testing::parse_barrier_spec(
      "eventually[0,12] (dist(robot, A) < 0.3) and eventually[15,30] (dist(robot, B) < 0.3)");
  model::Omni3 omni;
  control::ControllerSettings settings;
  settings.sampling_period = 0.02;
  control::Controller controller(omni, cbf::StaticObstacles{}, settings);
  SpecMission mission(spec);
  Crowd crowd;
  FollowerSettings follower;
  DetectionSettings detection;
  RunnerSettings runner_settings;
  runner_settings.duration = 36.0;
  runner_settings.seed = 5;
  runner_settings.record_step_time = false;
  Runner runner(controller, crowd, follower, detection, runner_settings, &mission);
  RunnerInitial initial;
  initial.user.position = Eigen::Vector2d(-4.0, 0.0);
  const Trace trace = runner.run(initial);

  ASSERT_EQ(mission.task_names().size(), 2u);
  EXPECT_EQ(mission.task_names()[1], "task2");
  EXPECT_EQ(mission.specification_barrier().task(1).text,
            "eventually[15,30] (dist(robot, B) < 0.3)");
  std::vector<double> times;
  std::vector<std::vector<double>> columns(3);
  int relaxed = 0;
  double min_barrier = 1e300;
  bool first_done_seen = false;
  for (const TraceRecord& r : trace) {
    ASSERT_EQ(r.num_tasks, 2);
    if (!r.detected) {
      EXPECT_FALSE(r.tasks[0].active);
      EXPECT_EQ(r.term_rows[static_cast<int>(control::TermKind::kStl)], 0);
      continue;
    }
    times.push_back(r.spec_clock);
    columns[0].push_back(r.robot.x());
    columns[1].push_back(r.robot.y());
    columns[2].push_back(r.robot.z());
    const int stl = static_cast<int>(control::TermKind::kStl);
    if (r.term_rows[stl] > 0) {
      if (r.stl_slack > 1e-9) {
        ++relaxed;
      } else {
        min_barrier = std::min(min_barrier, r.min_barrier[stl]);
      }
    }
    // Task 2 waits for task 1 (sequence), then runs.
    if (!r.tasks[0].done) {
      EXPECT_FALSE(r.tasks[1].active);
    }
    if (r.tasks[0].done && !first_done_seen) {
      first_done_seen = true;
      EXPECT_GE(r.tasks[0].robustness, 0.1);
    }
    if (r.tasks[0].active) {
      EXPECT_NEAR(r.tasks[0].robustness, 0.3 - (r.robot.head<2>() - Eigen::Vector2d(2, 0)).norm(),
                  1e-12);
      EXPECT_LE(r.tasks[0].gamma, 0.2);
    }
  }
  ASSERT_GT(times.size(), 100u);
  EXPECT_TRUE(first_done_seen);
  EXPECT_TRUE(trace.back().tasks[1].done);
  EXPECT_EQ(relaxed, 0);
  EXPECT_GE(min_barrier, -1e-6);
  const stl::Trace monitored({"robot.x", "robot.y", "robot.theta"}, std::move(times),
                             std::move(columns));
  EXPECT_GE(stl::robustness(spec.formula, monitored), 0.1 - 1e-6);
}

}  // namespace
}  // namespace cbfstl::sim

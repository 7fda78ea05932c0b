// The simulation loop end to end: a reach-goal run with Omni3 among a disc and a crossing
// pedestrian, detection starting the specification clock, what each step records, and
// determinism by seed.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/metrics.hpp"
#include "cbfstl/sim/runner.hpp"
#include "support/sim_scenarios.hpp"
#include "support/sim_trace_text.hpp"

namespace cbfstl::sim {
namespace {

using test::ReachScenario;

Trace run(ReachScenario& s) {
  Runner runner(*s.controller, s.crowd, s.follower, s.detection, s.runner, s.mission.get());
  return runner.run(s.initial);
}

TEST(Runner, ReachesTheGoalSafelyAfterDetection) {
  ReachScenario s;
  const Trace trace = run(s);
  ASSERT_EQ(trace.size(), 1501u);  // 30 s at 0.02 s, both ends

  // The user starts 5 m behind and walks up; detection within 3 m comes later than t = 0.
  ASSERT_TRUE(s.mission->detection_time().has_value());
  const double t_detect = *s.mission->detection_time();
  EXPECT_EQ(s.mission->detections(), 1);
  EXPECT_GT(t_detect, 0.5);
  EXPECT_LT(t_detect, 5.0);
  for (const TraceRecord& r : trace) {
    if (r.time < t_detect - 1e-9) {
      EXPECT_FALSE(r.detected);
      EXPECT_TRUE(std::isnan(r.spec_clock));
      EXPECT_EQ(r.term_rows[static_cast<int>(control::TermKind::kFieldOfView)], 0);
      EXPECT_EQ(r.term_rows[static_cast<int>(control::TermKind::kStl)], 0);
      // Before detection the robot has no task: it stays put.
      EXPECT_LT(r.planar_speed, 1e-6);
    } else {
      EXPECT_TRUE(r.detected);
      EXPECT_NEAR(r.spec_clock, r.time - t_detect, 1e-12);
      EXPECT_GT(r.term_rows[static_cast<int>(control::TermKind::kFieldOfView)], 0);
    }
  }

  const CrowdRecord people = CrowdRecord::replay(s.crowd, trace);
  const Metrics m = compute_metrics(trace, s.world, &people);
  EXPECT_EQ(m.collision_steps, 0);
  EXPECT_GT(m.min_obstacle_clearance, 0.0);
  EXPECT_GT(m.min_pedestrian_clearance, 0.0);
  EXPECT_LE(m.max_planar_speed, 1.0 + 1e-6);
  EXPECT_EQ(m.infeasible_steps, 0);
  EXPECT_EQ(m.failed_steps, 0);

  // The robot passed the crossing pedestrian's line and ended at the goal.
  const TraceRecord& last = trace.back();
  EXPECT_LT((last.robot.head<2>() - s.goal).norm(), 0.3);
  ASSERT_EQ(last.num_tasks, 1);
  EXPECT_TRUE(last.tasks[0].done);
  EXPECT_GT(last.tasks[0].robustness, 0.0);

  // The user came along: the follower heads for the slot behind the robot.
  EXPECT_LT((last.user_position - last.robot.head<2>()).norm(), 3.0);
  // Step times were measured.
  EXPECT_FALSE(std::isnan(m.step_time_max_us));
}

TEST(Runner, TheDefaultAnticipatingControllerCrossesWithoutContact) {
  // The default controller (anticipating rows on) yields to the crossing pedestrian beside
  // the disc, where it is squeezed between the disc, the pedestrian and its own user, and
  // nobody is touched.
  ReachScenario s;
  control::ControllerSettings settings;
  settings.max_speed = 1.0;
  settings.sampling_period = 0.02;
  ASSERT_GT(settings.anticipation.horizon, 0.0);
  s.controller = std::make_unique<control::Controller>(s.omni, s.world.obstacles(), settings);
  const Trace trace = run(s);
  const CrowdRecord people = CrowdRecord::replay(s.crowd, trace);
  const Metrics m = compute_metrics(trace, s.world, &people);
  EXPECT_EQ(m.collision_steps, 0);
  EXPECT_GT(m.min_pedestrian_clearance, 0.0);
  EXPECT_EQ(m.failed_steps, 0);
  EXPECT_LT((trace.back().robot.head<2>() - s.goal).norm(), 0.3);

  // The anticipating rows' slack is recorded: the robot gives way to the walker only partly.
  bool anticipation_slack = false;
  for (const TraceRecord& r : trace) anticipation_slack |= r.anticipation_slack > 0.0;
  EXPECT_TRUE(anticipation_slack);
}

TEST(Runner, RecordsWhatEachFallbackStepGaveUp) {
  // The paper's controller (no anticipating rows) meets a walker head-on at 2 m/s, faster
  // than its 1 m/s cap, with its user behind it: the hard rows conflict and the fallback
  // answers.
  ReachScenario s;
  std::vector<ScriptedPedestrian> walkers;
  walkers.push_back(ScriptedPedestrian::constant_velocity({8.0, 0.02}, {-2.0, 0.0}, 0.25));
  s.crowd = Crowd(std::move(walkers), {});
  const Trace trace = run(s);
  int fallback_steps = 0;
  bool people_slack = false;
  for (const TraceRecord& r : trace) {
    const bool infeasible = r.status == control::StepStatus::kInfeasible;
    EXPECT_EQ(infeasible, r.fallback != control::Fallback::kNone) << "t = " << r.time;
    if (!infeasible) {
      EXPECT_EQ(r.people_slack, 0.0) << "t = " << r.time;
    }
    fallback_steps += infeasible ? 1 : 0;
    people_slack |= r.people_slack > 0.0;
  }
  EXPECT_GT(fallback_steps, 0);
  EXPECT_TRUE(people_slack);
}

TEST(Runner, TheRobotPositionIsTheExactFlowOfTheRecordedCommands) {
  ReachScenario s;
  s.runner.duration = 4.0;
  const Trace trace = run(s);
  for (std::size_t k = 0; k + 1 < trace.size(); ++k) {
    const model::State next = s.omni.integrate(trace[k].robot, trace[k].input, s.runner.period);
    EXPECT_EQ(next, trace[k + 1].robot) << "step " << k;
  }
}

TEST(Runner, SameSeedSameTraceDifferentSeedDifferentTrace) {
  ReachScenario s;
  s.runner.duration = 12.0;
  const std::string first = test::trace_text(run(s));
  s.runner.record_step_time = false;
  const std::string second = test::trace_text(run(s));
  EXPECT_EQ(first, second);

  // A fresh scenario (new controller, mission and runner) with the same seed.
  ReachScenario fresh;
  fresh.runner.duration = 12.0;
  EXPECT_EQ(test::trace_text(run(fresh)), first);

  s.runner.seed = 12;
  EXPECT_NE(test::trace_text(run(s)), first);
}

TEST(Runner, NoMissionNoMotion) {
  ReachScenario s;
  s.runner.duration = 2.0;
  Runner runner(*s.controller, s.crowd, s.follower, s.detection, s.runner);
  const Trace trace = runner.run(s.initial);
  EXPECT_EQ(trace.back().robot, s.initial.robot);
  EXPECT_EQ(trace.back().num_tasks, 0);
}

TEST(Runner, SettingsAreValidated) {
  ReachScenario s;
  s.runner.period = 0.0;
  try {
    Runner runner(*s.controller, s.crowd, s.follower, s.detection, s.runner);
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "runner.period = 0: must be > 0");
  }
}

}  // namespace
}  // namespace cbfstl::sim

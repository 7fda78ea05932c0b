// Metrics on hand-made traces: clearances between surfaces, collisions, speeds, statuses,
// in-view ratio, step-time percentiles.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/metrics.hpp"

namespace cbfstl::sim {
namespace {

TraceRecord at(double t, double x, double y) {
  TraceRecord r;
  r.time = t;
  r.robot = model::State(x, y, 0.0);
  r.user_position = Eigen::Vector2d(x - 1.5, y);  // 1.5 m behind: clearance 1.5 - 0.55
  r.status = control::StepStatus::kSolved;
  r.fov_h1 = 0.5;
  r.fov_h2 = 0.5;
  r.user_distance = 1.5;
  r.user_view = UserView::kInView;
  return r;
}

TEST(Metrics, ClearancesAreBetweenSurfaces) {
  World world;
  world.add_disc({{0.0, 0.0}, 1.0});
  Trace trace{at(0.0, 3.0, 0.0), at(1.0, 2.0, 0.0), at(2.0, 1.2, 0.0), at(3.0, 0.0, 4.0)};
  const Metrics m = compute_metrics(trace, world, nullptr);  // robot radius 0.3
  EXPECT_EQ(m.steps, 4);
  EXPECT_NEAR(m.min_obstacle_clearance, 1.2 - 1.0 - 0.3, 1e-12);
  EXPECT_NEAR(m.min_user_clearance, 1.5 - 0.3 - 0.25, 1e-12);
  EXPECT_TRUE(std::isinf(m.min_pedestrian_clearance));
  EXPECT_NEAR(m.min_clearance, -0.1, 1e-12);
  EXPECT_EQ(m.collision_steps, 1);
}

TEST(Metrics, PedestriansAreEvaluatedAtEachRecordTime) {
  std::vector<ScriptedPedestrian> walkers;
  // Walks down the line x = 5 from y = 3 at 1 m/s.
  walkers.push_back(ScriptedPedestrian::constant_velocity({5.0, 3.0}, {0.0, -1.0}, 0.25));
  const Crowd crowd(std::move(walkers), {});
  Trace trace{at(0.0, 5.0, 0.0), at(2.0, 5.0, 0.0), at(2.5, 5.0, 0.0)};
  const CrowdRecord people = CrowdRecord::replay(crowd, trace);
  const Metrics m = compute_metrics(trace, World{}, &people);
  // At t = 2.5 the walker is at (5, 0.5): 0.5 - 0.25 - 0.3 = -0.05.
  EXPECT_NEAR(m.min_pedestrian_clearance, -0.05, 1e-12);
  EXPECT_EQ(m.collision_steps, 1);
  EXPECT_TRUE(std::isinf(m.min_obstacle_clearance));
}

TEST(Metrics, SpeedsStatusesAndView) {
  Trace trace;
  for (int k = 0; k < 10; ++k) trace.push_back(at(0.1 * k, 10.0, 0.0));
  trace[3].planar_speed = 0.9;
  trace[4].planar_speed = 1.0;
  trace[5].status = control::StepStatus::kRelaxed;
  trace[6].status = control::StepStatus::kRelaxed;
  trace[7].status = control::StepStatus::kInfeasible;
  trace[8].status = control::StepStatus::kInvalidInput;
  trace[1].user_view = UserView::kOutsideSector;
  trace[6].user_view = UserView::kTooFar;
  MetricsSettings s;
  s.view_from = 0.05;  // steps 1 .. 9
  const Metrics m = compute_metrics(trace, World{}, nullptr, s);
  EXPECT_DOUBLE_EQ(m.max_planar_speed, 1.0);
  EXPECT_EQ(m.relaxed_steps, 2);
  EXPECT_EQ(m.infeasible_steps, 1);
  EXPECT_EQ(m.failed_steps, 1);
  EXPECT_DOUBLE_EQ(m.in_view_ratio, 7.0 / 9.0);
  EXPECT_TRUE(std::isnan(m.step_time_p50_us));
}

TEST(Metrics, StepTimePercentilesByNearestRank) {
  Trace trace;
  // Step times 100, 99, ..., 1 us, plus one record that did not measure.
  for (int k = 0; k < 100; ++k) {
    trace.push_back(at(0.01 * k, 0.0, 0.0));
    trace.back().step_time_us = 100.0 - k;
  }
  trace.push_back(at(1.0, 0.0, 0.0));
  const Metrics m = compute_metrics(trace, World{}, nullptr);
  EXPECT_DOUBLE_EQ(m.step_time_p50_us, 50.0);
  EXPECT_DOUBLE_EQ(m.step_time_p99_us, 99.0);
  EXPECT_DOUBLE_EQ(m.step_time_max_us, 100.0);
}

TEST(Metrics, EmptyIntervalGivesNaNRatio) {
  MetricsSettings s;
  s.view_from = 5.0;
  s.view_to = 6.0;
  const Metrics m = compute_metrics(Trace{at(0.0, 0.0, 0.0)}, World{}, nullptr, s);
  EXPECT_TRUE(std::isnan(m.in_view_ratio));
}

TEST(Metrics, HoldTheSocialNavigationMetricsOfTheirAnalyses) {
  // The robot drives +x at 1 m/s into a person standing at (2, 0) (contact from t = 1.5 s),
  // a reach task active all along.
  Trace trace;
  for (int k = 0; k < 20; ++k) {
    trace.push_back(at(0.1 * k, 0.1 * k, 0.0));
    TraceRecord& r = trace.back();
    r.twist = model::Twist(1.0, 0.0, 0.0);
    r.planar_speed = 1.0;
    r.detected = true;
    r.num_tasks = 1;
    r.tasks[0] = {0, true, 0.0, 0.0, false};
  }
  CrowdRecord people(1, trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k) {
    people.step(k)[0] = {true, {{2.0, 0.0}, {0.0, 0.0}, 0.25}};
  }
  MetricsSettings s;
  s.reach_tasks = {0};
  const Metrics m = compute_metrics(trace, World{}, &people, s);
  ASSERT_EQ(m.contacts.contacts.size(), 1u);
  EXPECT_EQ(m.contacts.contacts[0].cause, ContactCause::kRobotMovedInto);
  EXPECT_EQ(m.contacts.robot_caused, 1);
  EXPECT_EQ(m.collision_steps, 5);  // records 15 .. 19, the same stretch
  EXPECT_NEAR(m.path.length, 1.9, 1e-12);
  EXPECT_EQ(m.freezing.time, 0.0);
  EXPECT_NEAR(m.proxemics.min_centre_distance, 0.1, 1e-12);
  EXPECT_NEAR(m.proxemics.min_centre_distance - 0.25 - 0.3, m.min_pedestrian_clearance, 1e-12);
  EXPECT_EQ(m.in_view_ratio, m.user.in_view_ratio());
}

TEST(Metrics, SettingsAreValidated) {
  MetricsSettings s;
  s.robot_radius = -0.3;
  try {
    (void)compute_metrics(Trace{}, World{}, nullptr, s);
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "metrics.robot_radius = -0.3: must be > 0");
  }
  s = MetricsSettings{};
  s.standing_speed = 0.0;
  EXPECT_THROW((void)compute_metrics(Trace{}, World{}, nullptr, s), Error);
  s = MetricsSettings{};
  s.personal_distance = 0.3;  // below the intimate 0.45
  EXPECT_THROW((void)compute_metrics(Trace{}, World{}, nullptr, s), Error);
  s = MetricsSettings{};
  s.reach_tasks = {kMaxTraceTasks};
  EXPECT_THROW((void)compute_metrics(Trace{}, World{}, nullptr, s), Error);
}

}  // namespace
}  // namespace cbfstl::sim

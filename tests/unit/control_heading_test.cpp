// The heading policy (ControllerSettings::heading): fixed, as the paper, keeps the heading
// unless a FOV row turns the robot; face_motion turns it towards its direction of travel, as
// far as the FOV rows allow.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/omni3.hpp"
#include "support/control_closed_loop.hpp"
#include "support/control_drive.hpp"

namespace cbfstl::control {
namespace {

constexpr double kPeriod = 0.02;

struct Drive {
  model::State end = model::State::Zero();
  double max_fov_slack = 0.0;
};

/// An Omni3 facing +x is sent to (0, 5): it travels sideways, along its body's +y.
Drive drive(HeadingPolicy heading, bool with_user, double seconds) {
  const model::Omni3 robot;
  ControllerSettings s;
  s.heading = heading;
  s.enable_fov = with_user;
  Controller controller(robot, {}, s);
  cbf::ReachGoalBarrierSettings goal;
  goal.goal = {0.0, 5.0};
  goal.gamma0 = -5.0;
  goal.rate = 0.5;
  cbf::ReachGoalBarrier barrier(goal);
  controller.set_stl_barrier(&barrier);
  test::Follower user;
  user.position = {-1.2, 0.0};  // behind the robot, in the FOV sector
  user.noise = 0.0;
  std::mt19937 rng(1);
  Drive out;
  const test::DriveSettings loop{kPeriod, test::steps_before(seconds, kPeriod)};
  out.end = test::drive(
      controller, model::State::Zero(), loop,
      [&](int, Observation& obs) {
        if (with_user) obs.user = user.observe();
      },
      [&](const StepResult& result, const model::State& next) {
        out.max_fov_slack = std::max(out.max_fov_slack, result.fov_slack);
        if (with_user) user.advance(next, kPeriod, rng);
      });
  return out;
}

TEST(Heading, FixedKeepsTheHeadingWhileTravellingSideways) {
  const Drive out = drive(HeadingPolicy::kFixed, false, 10.0);
  EXPECT_GT(out.end.y(), 4.0);
  EXPECT_NEAR(out.end.z(), 0.0, 1e-9);
}

TEST(Heading, FaceMotionTurnsTowardsTheDirectionOfTravel) {
  const Drive out = drive(HeadingPolicy::kFaceMotion, false, 10.0);
  EXPECT_GT(out.end.y(), 4.0);
  // Travelling along +y for most of the run: the heading ends near pi/2 (the robot slows at
  // the goal, below the speed that says where it travels, so the last turn may stop short).
  EXPECT_NEAR(out.end.z(), std::numbers::pi / 2.0, 0.2);
}

TEST(Heading, FaceMotionKeepsTheUserInView) {
  // The user follows behind; turning to face the motion must not cost any FOV slack.
  const Drive out = drive(HeadingPolicy::kFaceMotion, true, 10.0);
  EXPECT_GT(out.end.y(), 3.0);
  EXPECT_GT(out.end.z(), 0.5);
  EXPECT_EQ(out.max_fov_slack, 0.0);
}

}  // namespace
}  // namespace cbfstl::control

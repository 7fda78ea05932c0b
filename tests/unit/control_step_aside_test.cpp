// The fallback's step aside (docs/design/controller.md "Stepping aside"; step_aside.hpp): the time
// to contact worked out by hand, and a robot standing between a slow walker and its user that steps
// out of the walker's way where there is room, and stays where there is none.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/control/step_aside.hpp"
#include "cbfstl/model/single_integrator.hpp"

namespace cbfstl::control {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

TEST(StepAside, TimeToContactHeadOn) {
  // 2 m apart, closing at 1 m/s, touching at 0.5 m: after 1.5 s.
  EXPECT_NEAR(time_to_contact({2.0, 0.0}, {-1.0, 0.0}, 0.5, 3.0), 1.5, 1e-12);
  // The same beyond a 1 s horizon: none.
  EXPECT_EQ(time_to_contact({2.0, 0.0}, {-1.0, 0.0}, 0.5, 1.0), kNever);
}

TEST(StepAside, TimeToContactOffsetPass) {
  // 0.3 m off the line, touching at 0.5 m: ||(2 - t, 0.3)|| = 0.5 at t = 2 - 0.4 = 1.6 s.
  EXPECT_NEAR(time_to_contact({2.0, 0.3}, {-1.0, 0.0}, 0.5, 3.0), 1.6, 1e-12);
  // 0.6 m off the line passes by.
  EXPECT_EQ(time_to_contact({2.0, 0.6}, {-1.0, 0.0}, 0.5, 3.0), kNever);
  // Moving apart, or not moving relative to each other: never.
  EXPECT_EQ(time_to_contact({2.0, 0.0}, {1.0, 0.0}, 0.5, 3.0), kNever);
  EXPECT_EQ(time_to_contact({2.0, 0.0}, {0.0, 0.0}, 0.5, 3.0), kNever);
}

TEST(StepAside, TimeToContactAlreadyTouching) {
  // Within the distance: now while closing, never while parting or sliding past.
  EXPECT_EQ(time_to_contact({0.4, 0.0}, {-0.1, 0.0}, 0.5, 3.0), 0.0);
  EXPECT_EQ(time_to_contact({0.4, 0.0}, {0.1, 0.0}, 0.5, 3.0), kNever);
  EXPECT_EQ(time_to_contact({0.4, 0.0}, {0.0, 1.0}, 0.5, 3.0), kNever);
}

TEST(StepAside, EarliestContactOverPeopleAndUser) {
  // The robot (radius 0.3) stands; a person (0.25) 2 m to the left walks at it at 1 m/s
  // (touch at 0.55 m: after 1.45 s); the user 1 m to the right walks at it at 0.5 m/s
  // (after 0.9 s).
  const std::vector<cbf::Person> people{{{-2.0, 0.0}, {1.0, 0.0}}};
  const cbf::User user{{1.0, 0.0}, {-0.5, 0.0}};
  EXPECT_NEAR(earliest_contact({0.0, 0.0}, {0.0, 0.0}, people, &user, 0.3, 3.0), 0.9, 1e-12);
  EXPECT_NEAR(earliest_contact({0.0, 0.0}, {0.0, 0.0}, people, nullptr, 0.3, 3.0), 1.45, 1e-12);
}

TEST(StepAside, ClosesOnSomeoneOnlyNearThem) {
  const std::vector<cbf::Person> people{{{1.0, 0.0}, {0.0, 0.0}}};  // radius 0.25
  // Within 0.25 + 1.0 m: moving towards them closes, sideways or away does not.
  EXPECT_TRUE(closes_on_someone({0.0, 0.0}, {0.5, 0.0}, people, 1.0));
  EXPECT_FALSE(closes_on_someone({0.0, 0.0}, {0.0, 0.5}, people, 1.0));
  EXPECT_FALSE(closes_on_someone({0.0, 0.0}, {-0.5, 0.0}, people, 1.0));
  // Beyond 0.25 + 0.5 m the robot may walk towards them.
  EXPECT_FALSE(closes_on_someone({0.0, 0.0}, {0.5, 0.0}, people, 0.5));
}

TEST(StepAside, CandidatesAreEvenlySpacedAtTwoSpeeds) {
  const double v = 2.0;
  EXPECT_NEAR((step_aside_candidate(0, v) - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((step_aside_candidate(4, v) - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((step_aside_candidate(kStepAsideDirections, v) - Eigen::Vector2d(2.0, 0.0)).norm(),
              0.0, 1e-12);
  EXPECT_NEAR(step_aside_candidate(2 * kStepAsideDirections - 1, v).norm(), 2.0, 1e-12);
}

ControllerSettings step_aside_settings() {
  ControllerSettings s;
  s.enable_fov = false;
  s.max_speed = 1.0;
  s.anticipation.horizon = 3.0;
  return s;
}

/// The robot stands at the origin; a walker 0.8 m to its left comes at it at 0.5 m/s, half
/// the cap, and the user stands 0.9 m to its right, where the retreat would go. The walker's
/// row asks the robot away at 0.4 m/s, the user's allows 0.28 m/s towards them and the
/// fallback never closes on the user: the hard rows conflict and the relaxed people rows'
/// least violation is to stand, where the walker touches in 0.5 s.
struct Boxed {
  std::vector<cbf::Person> people{{{-0.8, 0.0}, {0.5, 0.0}}};
  cbf::User user{{0.9, 0.0}, {0.0, 0.0}};

  StepResult step(const ControllerSettings& settings) const {
    const model::SingleIntegrator robot;
    Controller controller(robot, {}, settings);
    Observation obs;
    obs.people = people;
    obs.user = user;
    StepResult result;
    controller.step(obs, result);
    return result;
  }
};

TEST(StepAside, StandingRobotStepsOutOfASlowWalkersWay) {
  const Boxed boxed;
  const StepResult result = boxed.step(step_aside_settings());
  ASSERT_EQ(result.status, StepStatus::kInfeasible);
  EXPECT_EQ(result.fallback, Fallback::kSteppedAside);
  const Eigen::Vector2d v = result.twist.head<2>();
  // Sideways, off the walker's line, and never towards the user.
  EXPECT_GE(std::abs(v.y()), 0.5 - 1e-6);
  EXPECT_LE(v.x(), 1e-6);
  EXPECT_LE(v.norm(), 1.0 + 1e-9);
  // Held, the command touches no one within the horizon.
  EXPECT_EQ(earliest_contact(Eigen::Vector2d::Zero(), v, boxed.people, &boxed.user, 0.3, 3.0),
            kNever);
}

TEST(StepAside, StaysWhereStandingPeopleCloseTheSides) {
  // The same with people standing 0.9 m above and below: every way out of the walker's line
  // closes on one of them or on the user, so the fallback stands (and is walked into).
  Boxed boxed;
  boxed.people.push_back({{0.0, 0.9}, {0.0, 0.0}});
  boxed.people.push_back({{0.0, -0.9}, {0.0, 0.0}});
  const StepResult result = boxed.step(step_aside_settings());
  ASSERT_EQ(result.status, StepStatus::kInfeasible);
  EXPECT_EQ(result.fallback, Fallback::kPeopleRelaxed);
  EXPECT_LE(result.twist.head<2>().norm(), 1e-3);
}

TEST(StepAside, OffWithoutAHorizon) {
  // anticipation.horizon 0 (the paper's controller): no look-ahead, the fallback stands.
  ControllerSettings s = step_aside_settings();
  s.anticipation.horizon = 0.0;
  const StepResult result = Boxed{}.step(s);
  ASSERT_EQ(result.status, StepStatus::kInfeasible);
  EXPECT_EQ(result.fallback, Fallback::kPeopleRelaxed);
  EXPECT_LE(result.twist.head<2>().norm(), 1e-3);
  EXPECT_EQ(to_string(Fallback::kSteppedAside), "stepped_aside");
}

}  // namespace
}  // namespace cbfstl::control

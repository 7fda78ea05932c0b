// Social force pedestrians: the interaction law at hand-computed points, then walkers in free
// space, head-on, round obstacles and round a visible (or through an invisible) robot, and
// determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/social_force.hpp"
#include "cbfstl/sim/social_force_motion.hpp"
#include "cbfstl/sim/world.hpp"
#include "support/sim_crowd_drive.hpp"

namespace cbfstl::sim {
namespace {

using test::nobody_around;

constexpr double kPeriod = 0.02;  // the runner's default [s]

ScriptedPedestrian walker(Eigen::Vector2d from, Eigen::Vector2d to, double speed,
                          EndBehavior at_end = EndBehavior::kStand, double start_time = 0.0) {
  ScriptedPedestrianSettings s;
  s.waypoints = {{from, speed}, {to, speed}};
  s.at_end = at_end;
  s.start_time = start_time;
  return ScriptedPedestrian(s);
}

// --- The law -------------------------------------------------------------------------------

TEST(SocialForceLaw, StandingPartnerAheadPushesBackAndToTheRight) {
  // Both standing, j 1 m ahead on +x: D = e = +x, theta = 0 (counted as j on the left),
  // B = gamma, d = gap + 2 * 0.25 = 1 m: f = -A exp(-1 / gamma) (t + n), n = +y.
  const SocialForceSettings s;
  const Eigen::Vector2d a =
      interaction_acceleration(s, {{0.0, 0.0}, {0.0, 0.0}, 0.25}, {{1.0, 0.0}, {0.0, 0.0}, 0.25});
  const double expected = -s.strength * std::exp(-1.0 / s.gamma);
  EXPECT_NEAR(a.x(), expected, 1e-12);
  EXPECT_NEAR(a.y(), expected, 1e-12);
}

TEST(SocialForceLaw, ABiggerBodyIsFeltFromItsSurface) {
  const SocialForceSettings s;
  const AgentState self{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  // A 0.3 m robot 1.05 m away leaves the same 0.5 m gap as a person 1 m away.
  const Eigen::Vector2d robot = interaction_acceleration(s, self, {{1.05, 0.0}, {0.0, 0.0}, 0.3});
  const Eigen::Vector2d person = interaction_acceleration(s, self, {{1.0, 0.0}, {0.0, 0.0}, 0.25});
  EXPECT_NEAR((robot - person).norm(), 0.0, 1e-12);
}

TEST(SocialForceLaw, AnisotropicPeopleAheadMatterMoreThanPeopleBehind) {
  const SocialForceSettings s;
  const AgentState self{{0.0, 0.0}, {1.3, 0.0}, 0.25};
  const double ahead = interaction_acceleration(s, self, {{2.0, 0.0}, {0.0, 0.0}, 0.25}).norm();
  const double behind = interaction_acceleration(s, self, {{-2.0, 0.0}, {0.0, 0.0}, 0.25}).norm();
  EXPECT_GT(ahead, 0.1);
  EXPECT_LT(behind, 0.01 * ahead);
}

TEST(SocialForceLaw, NothingBeyondTheCutOffAndBodiesPushWhenTheyOverlap) {
  SocialForceSettings s;
  const AgentState self{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  EXPECT_EQ(interaction_acceleration(s, self, {{6.6, 0.0}, {0.0, 0.0}, 0.25}),
            Eigen::Vector2d::Zero());
  s.strength = 0.0;  // the body force alone: k/m * overlap, away from the other
  const Eigen::Vector2d a = interaction_acceleration(s, self, {{0.4, 0.0}, {0.0, 0.0}, 0.25});
  EXPECT_NEAR(a.x(), -s.body_stiffness * 0.1, 1e-9);
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
}

TEST(SocialForceLaw, WallRepulsionAlongTheNormal) {
  SocialForceSettings s;
  s.strength = 0.0;  // the Helbing-Molnar wall term alone
  cbf::StaticObstacles walls;
  walls.segments.push_back({{-5.0, 1.0}, {5.0, 1.0}});
  const Eigen::Vector2d a = obstacle_acceleration(s, {{0.0, 0.0}, {0.0, 0.0}, 0.25}, walls);
  EXPECT_NEAR(a.x(), 0.0, 1e-12);
  EXPECT_NEAR(a.y(), -s.wall_strength * std::exp(-0.75 / s.wall_range), 1e-12);
}

TEST(SocialForceSettings, ValidateNamesFieldAndValue) {
  SocialForceSettings s;
  EXPECT_NO_THROW(s.validate());
  s.tau = 0.0;
  try {
    s.validate();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "social_force.tau = 0: must be > 0");
  }
  s = {};
  s.max_speed_factor = 0.5;
  EXPECT_THROW(s.validate(), Error);
  EXPECT_THROW((SocialForceMotion(Crowd(), {}, s)), Error);
}

// --- Walkers -------------------------------------------------------------------------------

// Smallest surface gap between members a and b over a run (both present).
double min_gap(const test::CrowdRun& run, int a, int b) {
  double gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < run.steps(); ++k) {
    const PedestrianSample& p = run.at(k, a);
    const PedestrianSample& q = run.at(k, b);
    if (!p.present || !q.present) continue;
    gap = std::min(
        gap, (p.person.position - q.person.position).norm() - p.person.radius - q.person.radius);
  }
  return gap;
}

// First step at which member i is within `distance` of `goal`, or -1.
int first_step_near(const test::CrowdRun& run, int i, const Eigen::Vector2d& goal,
                    double distance) {
  for (int k = 0; k < run.steps(); ++k) {
    const PedestrianSample& p = run.at(k, i);
    if (p.present && (p.person.position - goal).norm() <= distance) return k;
  }
  return -1;
}

TEST(SocialForceMotion, FreeSpaceWalkerReachesItsGoalAtItsDesiredSpeed) {
  Crowd crowd({walker({0.0, 0.0}, {12.0, 0.0}, 1.2)}, {});
  SocialForceMotion motion(crowd, {}, {});
  const test::CrowdRun run = test::drive(motion, 750, [](double) { return nobody_around(); });
  // It starts at its desired velocity: from x = 1 to x = 9 takes 8 / 1.2 s (within 1 %).
  const int at1 = first_step_near(run, 0, {1.0, 0.0}, 0.012);
  const int at9 = first_step_near(run, 0, {9.0, 0.0}, 0.012);
  ASSERT_GE(at1, 0);
  ASSERT_GE(at9, 0);
  EXPECT_NEAR((at9 - at1) * kPeriod, 8.0 / 1.2, 0.01 * 8.0 / 1.2);
  // It stands at its last waypoint (within the arrival distance, where it slows down).
  const PedestrianSample& end = run.at(run.steps() - 1, 0);
  ASSERT_TRUE(end.present);
  EXPECT_LT((end.person.position - Eigen::Vector2d(12.0, 0.0)).norm(), 0.05);
  EXPECT_LT(end.person.velocity.norm(), 0.05);
}

TEST(SocialForceMotion, RecordedPersonWalksToItsLastSampleAtItsMeanSpeedThenDisappears) {
  // 6 m in 5 s (mean speed 1.2 m/s) along an L-shaped recording from t = 1 s.
  TrackPedestrian track({{1.0, {0.0, 0.0}}, {3.0, {3.0, 0.0}}, {6.0, {3.0, 3.0}}});
  Crowd crowd({}, {track});
  SocialForceMotion motion(crowd, {}, {});
  const test::CrowdRun run = test::drive(motion, 600, [](double) { return nobody_around(); });
  EXPECT_FALSE(run.at(49, 0).present);  // t = 0.98 s
  ASSERT_TRUE(run.at(50, 0).present);   // t = 1 s, at its first sample
  EXPECT_EQ(run.at(50, 0).person.position, Eigen::Vector2d(0.0, 0.0));
  // Straight for (3, 3), 4.24 m, at 1.2 m/s; gone once within the arrival distance.
  int last_present = -1;
  for (int k = 0; k < run.steps(); ++k) {
    if (run.at(k, 0).present) last_present = k;
  }
  const double straight = std::sqrt(18.0) - SocialForceSettings{}.arrival_distance;
  EXPECT_NEAR((last_present - 50) * kPeriod, straight / 1.2, 0.05);
  const PedestrianSample& mid = run.at(150, 0);  // t = 3 s
  EXPECT_NEAR(mid.person.velocity.norm(), 1.2, 1e-6);
  EXPECT_NEAR(mid.person.position.x(), mid.person.position.y(), 1e-9);
}

TEST(SocialForceMotion, HeadOnWalkersPassWithoutOverlap) {
  Crowd crowd({walker({-6.0, 0.0}, {6.0, 0.0}, 1.3), walker({6.0, 0.0}, {-6.0, 0.0}, 1.3)}, {});
  SocialForceMotion motion(crowd, {}, {});
  const test::CrowdRun run = test::drive(motion, 900, [](double) { return nobody_around(); });
  EXPECT_GT(min_gap(run, 0, 1), 0.0);
  // Both get through: each stands near its goal at the end.
  EXPECT_LT((run.at(899, 0).person.position - Eigen::Vector2d(6.0, 0.0)).norm(), 0.1);
  EXPECT_LT((run.at(899, 1).person.position - Eigen::Vector2d(-6.0, 0.0)).norm(), 0.1);
}

// Smallest clearance (surface gap) of member i to the obstacles over a run.
double min_obstacle_gap(const test::CrowdRun& run, int i, const World& world) {
  double gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < run.steps(); ++k) {
    const PedestrianSample& p = run.at(k, i);
    if (!p.present) continue;
    gap = std::min(gap, world.distance_to_obstacles(p.person.position) - p.person.radius);
  }
  return gap;
}

TEST(SocialForceMotion, WalkerGoesRoundADiscOnItsPathWithoutTouchingIt) {
  World world;
  world.add_disc({{5.0, 0.0}, 0.6});
  Crowd crowd({walker({0.0, 0.0}, {10.0, 0.0}, 1.2)}, {});
  SocialForceMotion motion(crowd, world.obstacles(), {});
  const test::CrowdRun run = test::drive(motion, 1000, [](double) { return nobody_around(); });
  EXPECT_GT(min_obstacle_gap(run, 0, world), 0.0);
  EXPECT_LT((run.at(999, 0).person.position - Eigen::Vector2d(10.0, 0.0)).norm(), 0.1);
}

TEST(SocialForceMotion, WalkerKeepsOffAWallAndGoesRoundAPolygon) {
  // The first walker's goal lies behind a long wall: it presses on for the whole run. The
  // second one's lies behind a box it can walk round.
  World world;
  const std::vector<Eigen::Vector2d> wall{{3.0, -4.0}, {3.0, 4.0}};
  world.add_wall(wall);
  world.add_polygon({{{-3.0, -1.0}, {-3.0, 1.0}, {-5.0, 1.0}, {-5.0, -1.0}}});
  Crowd crowd({walker({0.0, 0.0}, {6.0, 0.0}, 1.3), walker({0.0, 0.0}, {-6.0, 0.3}, 1.3)}, {});
  SocialForceMotion motion(crowd, world.obstacles(), {});
  const test::CrowdRun run = test::drive(motion, 1000, [](double) { return nobody_around(); });
  EXPECT_GT(min_obstacle_gap(run, 0, world), 0.0);
  EXPECT_GT(min_obstacle_gap(run, 1, world), 0.0);
  EXPECT_LT((run.at(999, 1).person.position - Eigen::Vector2d(-6.0, 0.3)).norm(), 0.3);
}

Surroundings robot_standing_at(const Eigen::Vector2d& p) {
  Surroundings s = nobody_around();
  s.robot_position = p;
  s.robot_radius = 0.3;
  return s;
}

TEST(SocialForceMotion, VisibleRobotIsAvoidedAnInvisibleOneIsWalkedThrough) {
  Crowd crowd({walker({0.0, 0.0}, {10.0, 0.0}, 1.2)}, {});
  const Eigen::Vector2d robot(5.0, 0.0);
  const auto around = [&](double) { return robot_standing_at(robot); };
  const auto min_robot_gap = [&](const test::CrowdRun& run) {
    double gap = std::numeric_limits<double>::infinity();
    for (int k = 0; k < run.steps(); ++k) {
      gap = std::min(gap, (run.at(k, 0).person.position - robot).norm() - 0.25 - 0.3);
    }
    return gap;
  };

  SocialForceMotion seen(crowd, {}, {});
  const test::CrowdRun avoided = test::drive(seen, 1000, around);
  EXPECT_GT(min_robot_gap(avoided), 0.0);

  SocialForceSettings invisible;
  invisible.robot_visible = false;
  SocialForceMotion unseen(crowd, {}, invisible);
  const test::CrowdRun straight = test::drive(unseen, 1000, around);
  double max_lateral = 0.0;
  for (int k = 0; k < straight.steps(); ++k) {
    max_lateral = std::max(max_lateral, std::abs(straight.at(k, 0).person.position.y()));
  }
  EXPECT_EQ(max_lateral, 0.0);
  EXPECT_LT(min_robot_gap(straight), -0.5);  // it walked right through the robot's centre
}

TEST(SocialForceMotion, APersonDoesNotEnterIntoABodyItSeesButWaitsTillThePlaceIsClear) {
  // The recording starts at t = 1 s where the robot stands until t = 2 s (a tracker may first
  // see someone anywhere); then the robot is 5 m away.
  TrackPedestrian track({{1.0, {0.0, 0.0}}, {4.0, {3.0, 0.0}}});
  Crowd crowd({}, {track});
  const auto around = [](double t) {
    return robot_standing_at(t < 2.0 ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(5.0, 0.0));
  };
  SocialForceMotion seen(crowd, {}, {});
  const test::CrowdRun waited = test::drive(seen, 200, around);
  EXPECT_FALSE(waited.at(50, 0).present);  // t = 1 s: its time, but the robot is there
  EXPECT_FALSE(waited.at(99, 0).present);  // t = 1.98 s
  int entered = -1;
  for (int k = 0; k < waited.steps() && entered < 0; ++k) {
    if (waited.at(k, 0).present) entered = k;
  }
  ASSERT_GE(entered, 100);
  EXPECT_LE(entered, 101);  // within a step of the robot leaving
  // At its first position, or one step's walk (1 m/s here) from it.
  EXPECT_LT(waited.at(entered, 0).person.position.norm(), 1.01 * kPeriod);

  // Within 0.2 m of the body's surface is not clear either; beyond it is.
  const auto near = [](double gap) {
    return [gap](double) { return robot_standing_at({0.25 + 0.3 + gap, 0.0}); };
  };
  SocialForceMotion close(crowd, {}, {});
  EXPECT_FALSE(test::drive(close, 60, near(0.19)).at(50, 0).present);
  SocialForceMotion clear(crowd, {}, {});
  EXPECT_TRUE(test::drive(clear, 60, near(0.21)).at(50, 0).present);

  // A robot it does not see does not keep it out.
  SocialForceSettings invisible;
  invisible.robot_visible = false;
  SocialForceMotion unseen(crowd, {}, invisible);
  EXPECT_TRUE(test::drive(unseen, 60, around).at(50, 0).present);

  // Nor does anything keep it out past its recorded end (plus the slack): it never enters.
  const auto parked = [](double) { return robot_standing_at({0.0, 0.0}); };
  SocialForceSettings short_slack;
  short_slack.track_end_slack = 1.0;  // gone after t = 5 s
  SocialForceMotion blocked(crowd, {}, short_slack);
  const test::CrowdRun never = test::drive(blocked, 400, parked);
  for (int k = 0; k < never.steps(); ++k) ASSERT_FALSE(never.at(k, 0).present) << k;
}

TEST(SocialForceMotion, TheUserIsAvoidedUnlessInvisible) {
  Crowd crowd({walker({0.0, 0.0}, {10.0, 0.0}, 1.2)}, {});
  Surroundings around = nobody_around();
  around.user_position = {5.0, 0.0};
  const auto min_user_gap = [&](const test::CrowdRun& run) {
    double gap = std::numeric_limits<double>::infinity();
    for (int k = 0; k < run.steps(); ++k) {
      gap = std::min(gap, (run.at(k, 0).person.position - around.user_position).norm() - 0.5);
    }
    return gap;
  };
  SocialForceMotion seen(crowd, {}, {});
  EXPECT_GT(min_user_gap(test::drive(seen, 1000, [&](double) { return around; })), 0.0);
  SocialForceSettings invisible;
  invisible.user_visible = false;
  SocialForceMotion unseen(crowd, {}, invisible);
  EXPECT_LT(min_user_gap(test::drive(unseen, 1000, [&](double) { return around; })), -0.4);
}

TEST(SocialForceMotion, ABlockedRecordedPersonDisappearsAtItsEndTimePlusTheSlack) {
  // Its last sample lies behind a long wall: it never arrives.
  World world;
  const std::vector<Eigen::Vector2d> wall{{2.0, -5.0}, {2.0, 5.0}};
  world.add_wall(wall);
  TrackPedestrian track({{0.0, {0.0, 0.0}}, {4.0, {4.0, 0.0}}});
  Crowd crowd({}, {track});
  SocialForceSettings settings;
  settings.track_end_slack = 2.0;
  SocialForceMotion motion(crowd, world.obstacles(), settings);
  const test::CrowdRun run = test::drive(motion, 400, [](double) { return nobody_around(); });
  EXPECT_TRUE(run.at(300, 0).present);   // t = 6 s = end + slack: still there
  EXPECT_FALSE(run.at(301, 0).present);  // then gone
  EXPECT_LT(run.at(300, 0).person.position.x(), 2.0 - 0.25);
}

TEST(SocialForceMotion, EndBehavioursAndTimes) {
  Crowd crowd({walker({0.0, 0.0}, {2.0, 0.0}, 1.0, EndBehavior::kDisappear, 1.0),
               walker({0.0, 5.0}, {2.0, 5.0}, 1.0, EndBehavior::kContinue)},
              {});
  SocialForceMotion motion(crowd, {}, {});
  const test::CrowdRun run = test::drive(motion, 300, [](double) { return nobody_around(); });
  EXPECT_FALSE(run.at(49, 0).present);
  EXPECT_TRUE(run.at(50, 0).present);
  EXPECT_FALSE(run.at(299, 0).present);         // arrived at t ~ 2.7 s and gone
  const PedestrianSample& on = run.at(299, 1);  // walked on past (2, 5) at 1 m/s
  ASSERT_TRUE(on.present);
  EXPECT_NEAR(on.person.velocity.x(), 1.0, 1e-6);
  EXPECT_GT(on.person.position.x(), 5.0);
}

TEST(SocialForceMotion, SameInputsSameMotionBitForBit) {
  World world;
  world.add_disc({{0.0, 0.0}, 0.8});
  std::vector<ScriptedPedestrian> walkers;
  for (int i = 0; i < 12; ++i) {
    const double angle = 0.5236 * i;
    const Eigen::Vector2d p(6.0 * std::cos(angle), 6.0 * std::sin(angle));
    walkers.push_back(walker(p, -p, 1.0 + 0.03 * i));
  }
  Crowd crowd(std::move(walkers), {});
  const auto around = [](double t) {
    Surroundings s;
    s.robot_position = {-4.0 + 0.5 * t, 1.0};
    s.robot_velocity = {0.5, 0.0};
    s.user_position = {-5.0 + 0.5 * t, 1.0};
    s.user_velocity = {0.5, 0.0};
    return s;
  };
  SocialForceMotion motion(crowd, world.obstacles(), {});
  const test::CrowdRun first = test::drive(motion, 800, around);
  const test::CrowdRun again = test::drive(motion, 800, around);  // reset() then the same run
  SocialForceMotion fresh(crowd, world.obstacles(), {});
  const test::CrowdRun other = test::drive(fresh, 800, around);
  int compared = 0;
  for (std::size_t k = 0; k < first.samples.size(); ++k) {
    ASSERT_EQ(first.samples[k].present, again.samples[k].present);
    ASSERT_EQ(first.samples[k].person.position, again.samples[k].person.position) << k;
    ASSERT_EQ(first.samples[k].person.velocity, other.samples[k].person.velocity) << k;
    compared += first.samples[k].present ? 1 : 0;
    ASSERT_TRUE(first.samples[k].person.position.allFinite());
  }
  EXPECT_GT(compared, 5000);
  // Twelve people crossing through one point round a disc: nobody overlaps anybody.
  for (int a = 0; a < 12; ++a) {
    EXPECT_GT(min_obstacle_gap(first, a, world), 0.0) << a;
    for (int b = a + 1; b < 12; ++b) EXPECT_GT(min_gap(first, a, b), -0.05) << a << " " << b;
  }
}

}  // namespace
}  // namespace cbfstl::sim

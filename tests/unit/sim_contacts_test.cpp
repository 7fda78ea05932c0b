// Contacts with attribution on hand-made traces and crowd records: a track that starts inside
// the robot, a person walking into a standing robot, the robot driving into a standing person;
// obstacle and user contacts counted apart; durations and clearances by hand.

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "cbfstl/sim/contacts.hpp"

namespace cbfstl::sim {
namespace {

constexpr double kDt = 0.1;

// n records kDt apart, the robot standing at the origin facing +x, the user 5 m behind it.
Trace standing_robot(int n) {
  Trace trace(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    TraceRecord& r = trace[static_cast<std::size_t>(k)];
    r.time = kDt * k;
    r.robot = model::State(0.0, 0.0, 0.0);
    r.user_position = {-5.0, 0.0};
    r.status = control::StepStatus::kSolved;
  }
  return trace;
}

// The robot driving along +x at `speed` from x = 0.
Trace driving_robot(int n, double speed) {
  Trace trace = standing_robot(n);
  for (int k = 0; k < n; ++k) {
    TraceRecord& r = trace[static_cast<std::size_t>(k)];
    r.robot = model::State(speed * r.time, 0.0, 0.0);
    r.twist = model::Twist(speed, 0.0, 0.0);
    r.planar_speed = speed;
    r.user_position = {speed * r.time - 5.0, 0.0};
  }
  return trace;
}

// One person (radius 0.25) at x(t) = x0 + vx t on the x axis, present from record `first`.
CrowdRecord one_person(const Trace& trace, double x0, double vx, int first = 0) {
  CrowdRecord people(1, trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k) {
    PedestrianSample& s = people.step(k)[0];
    s.present = static_cast<int>(k) >= first;
    s.person.position = {x0 + vx * trace[k].time, 0.0};
    s.person.velocity = {vx, 0.0};
    s.person.radius = 0.25;
  }
  return people;
}

// Robot radius 0.3 + person radius 0.25: contact when the centres are nearer than 0.55 m.

TEST(Contacts, ATrackStartingInsideTheRobotAppearedOnIt) {
  // The robot drives towards where the track appears: the class is still appeared_on_robot.
  const Trace trace = driving_robot(10, 0.5);
  const CrowdRecord people =
      one_person(trace, 0.6, 0.0, 3);  // 0.45 m from the robot (at 0.15) when it appears
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 1u);
  EXPECT_EQ(c.contacts[0].cause, ContactCause::kAppearedOnRobot);
  EXPECT_EQ(c.contacts[0].with, ClearanceTo::kPedestrian);
  EXPECT_EQ(c.contacts[0].person, 0);
  EXPECT_EQ(c.contacts[0].start_step, 3);
  EXPECT_EQ(c.pedestrian_by_cause[0], 1);
  EXPECT_EQ(c.robot_caused, 0);
}

TEST(Contacts, APersonPresentAtTheFirstRecordInContactAppearedOnTheRobot) {
  const Trace trace = standing_robot(3);
  const CrowdRecord people = one_person(trace, 0.4, 0.0);
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 1u);
  EXPECT_EQ(c.contacts[0].cause, ContactCause::kAppearedOnRobot);
  EXPECT_EQ(c.contacts[0].steps, 3);
}

TEST(Contacts, APersonWalkingIntoAStandingRobotWalkedIntoIt) {
  // From x = 2 at 1 m/s towards the robot: at record k the centre is 2 - 0.1 k away, < 0.55
  // first at k = 15 (0.5 m); it walks on to 0.1 m at k = 19.
  const Trace trace = standing_robot(20);
  const CrowdRecord people = one_person(trace, 2.0, -1.0);
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 1u);
  const Contact& contact = c.contacts[0];
  EXPECT_EQ(contact.cause, ContactCause::kWalkedIntoRobot);
  EXPECT_EQ(contact.start_step, 15);
  EXPECT_DOUBLE_EQ(contact.start_time, 1.5);
  EXPECT_EQ(contact.steps, 5);
  // Records 15 .. 19; the last one lasts 0: 4 steps of 0.1 s.
  EXPECT_NEAR(contact.duration, 0.4, 1e-12);
  EXPECT_EQ(contact.robot_speed, 0.0);
  EXPECT_NEAR(contact.onset_clearance, 0.5 - 0.55, 1e-12);
  EXPECT_NEAR(contact.min_clearance, 0.1 - 0.55, 1e-12);
  EXPECT_EQ(c.pedestrian_by_cause[static_cast<std::size_t>(ContactCause::kWalkedIntoRobot)], 1);
  EXPECT_EQ(c.robot_caused, 0);
}

TEST(Contacts, APersonCatchingUpWithARobotMovingAwayWalkedIntoIt) {
  // The robot drives +x at 0.5 m/s; the person comes from behind at 1.5 m/s.
  const Trace trace = driving_robot(20, 0.5);
  const CrowdRecord people = one_person(trace, -1.5, 1.5);
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 1u);
  EXPECT_EQ(c.contacts[0].cause, ContactCause::kWalkedIntoRobot);
  EXPECT_DOUBLE_EQ(c.contacts[0].robot_speed, 0.5);
}

TEST(Contacts, TheRobotDrivingIntoAStandingPersonMovedIntoIt) {
  // Robot at 1 m/s from 0, the person standing at 2: gap 2 - 0.1 k < 0.55 first at k = 15.
  Trace trace = driving_robot(18, 1.0);
  trace[14].status = control::StepStatus::kRelaxed;  // the step that led into it
  const CrowdRecord people = one_person(trace, 2.0, 0.0);
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 1u);
  const Contact& contact = c.contacts[0];
  EXPECT_EQ(contact.cause, ContactCause::kRobotMovedInto);
  EXPECT_EQ(contact.start_step, 15);
  EXPECT_DOUBLE_EQ(contact.robot_speed, 1.0);
  EXPECT_EQ(contact.status, control::StepStatus::kRelaxed);
  EXPECT_EQ(c.pedestrian_by_cause[static_cast<std::size_t>(ContactCause::kRobotMovedInto)], 1);
  EXPECT_EQ(c.robot_caused, 1);
}

TEST(Contacts, ASideOnApproachIsTheRobotsWhenItsVelocityPointsAtThePerson) {
  // The robot turned by 90 deg drives along world +x with body velocity (0, -1): the world
  // velocity is (0 * c - (-1) * s, ...) = (1, 0), towards the person at x = 2.
  Trace trace = driving_robot(18, 1.0);
  for (TraceRecord& r : trace) {
    r.robot.z() = std::numbers::pi / 2.0;
    r.twist = model::Twist(0.0, -1.0, 0.0);
  }
  const CrowdRecord people = one_person(trace, 2.0, 0.0);
  EXPECT_EQ(find_contacts(trace, World{}, &people, {}).contacts.at(0).cause,
            ContactCause::kRobotMovedInto);
  // Body velocity (0, +1) is world (-1, 0): away from the person, who then came to it.
  for (TraceRecord& r : trace) r.twist = model::Twist(0.0, 1.0, 0.0);
  EXPECT_EQ(find_contacts(trace, World{}, &people, {}).contacts.at(0).cause,
            ContactCause::kWalkedIntoRobot);
}

TEST(Contacts, ObstacleAndUserContactsAreCountedApart) {
  World world;
  world.add_disc({{0.0, 1.0}, 0.5});  // clearance from the origin 1 - 0.5 - 0.3 = 0.2
  Trace trace = standing_robot(6);
  trace[1].robot = model::State(0.0, 0.3, 0.0);   // obstacle clearance -0.1
  trace[2].robot = model::State(0.0, 0.25, 0.0);  // -0.05
  trace[4].user_position = {-0.5, 0.0};           // user: 0.5 - 0.25 - 0.3 = -0.05
  const ContactMetrics c = find_contacts(trace, world, nullptr, {});
  ASSERT_EQ(c.contacts.size(), 2u);
  EXPECT_EQ(c.contacts[0].with, ClearanceTo::kObstacle);
  EXPECT_EQ(c.contacts[0].cause, ContactCause::kRobotMovedInto);
  EXPECT_EQ(c.contacts[0].steps, 2);
  EXPECT_NEAR(c.contacts[0].min_clearance, -0.1, 1e-12);
  EXPECT_EQ(c.contacts[1].with, ClearanceTo::kUser);
  EXPECT_EQ(c.contacts[1].person, -1);
  EXPECT_EQ(c.contacts[1].cause, ContactCause::kWalkedIntoRobot);  // the robot stood
  EXPECT_EQ(c.obstacle, 1);
  EXPECT_EQ(c.user, 1);
  EXPECT_EQ(c.pedestrian_by_cause, (std::array<int, kNumContactCauses>{}));
  EXPECT_EQ(c.robot_caused, 1);  // the obstacle
}

// An L-shaped wall (wall 0: y = -0.5 for x <= 0.5, then x = 0.5 upwards) and a crate (disc 0,
// radius 0.3) at (-0.5, 0.2). The robot (radius 0.3) touches the wall from record 1 to 3,
// round the wall's corner at record 2, and the crate at record 3 while still on the wall.
struct WallAndCrate {
  World world;
  Trace trace = standing_robot(5);
  WallAndCrate() {
    world.add_disc({{-0.5, 0.2}, 0.3});
    const std::vector<Eigen::Vector2d> wall{{-2.0, -0.5}, {0.5, -0.5}, {0.5, 2.0}};
    world.add_wall(wall);
    trace[0].robot = model::State(-1.5, 1.5, 0.0);    // clear of both
    trace[1].robot = model::State(-1.0, -0.3, 0.0);   // wall 0.2 - 0.3; crate 0.71 - 0.6
    trace[2].robot = model::State(0.3, -0.3, 0.0);    // both wall segments 0.2 - 0.3
    trace[3].robot = model::State(-0.5, -0.25, 0.0);  // wall 0.25 - 0.3; crate 0.45 - 0.6
    trace[4].robot = model::State(-1.5, 1.5, 0.0);
  }
};

TEST(Contacts, EachObstacleIsItsOwnContactNamedAsInTheScenario) {
  const WallAndCrate scene;
  const ContactMetrics c = find_contacts(scene.trace, scene.world, nullptr, {});
  ASSERT_EQ(c.contacts.size(), 2u);
  const Contact& wall = c.contacts[0];
  EXPECT_EQ(wall.with, ClearanceTo::kObstacle);
  EXPECT_EQ(wall.obstacle, "world.walls[0]");
  EXPECT_EQ(wall.start_step, 1);
  EXPECT_EQ(wall.steps, 3);  // one wall, one contact, round its corner too
  EXPECT_NEAR(wall.min_clearance, -0.1, 1e-12);
  EXPECT_NEAR(wall.end_time(), 0.4, 1e-12);  // its last record's step ends at record 4
  const Contact& crate = c.contacts[1];
  EXPECT_EQ(crate.obstacle, "world.discs[0]");
  EXPECT_EQ(crate.start_step, 3);  // while the wall's contact is still open
  EXPECT_EQ(crate.steps, 1);
  EXPECT_NEAR(crate.onset_clearance, 0.45 - 0.3 - 0.3, 1e-12);
  EXPECT_EQ(crate.person, -1);
  EXPECT_EQ(c.obstacle, 2);
  EXPECT_EQ(c.robot_caused, 2);
}

TEST(Contacts, AContactThatEndsAndStartsAgainIsTwoContacts) {
  Trace trace = standing_robot(5);
  CrowdRecord people = one_person(trace, 2.0, 0.0);
  people.step(1)[0].person.position = {0.5, 0.0};
  people.step(3)[0].person.position = {0.5, 0.0};
  const ContactMetrics c = find_contacts(trace, World{}, &people, {});
  ASSERT_EQ(c.contacts.size(), 2u);
  EXPECT_EQ(c.contacts[0].start_step, 1);
  EXPECT_EQ(c.contacts[1].start_step, 3);
  EXPECT_EQ(c.contacts[1].steps, 1);
}

TEST(Contacts, NamesAreTheSummaryKeys) {
  EXPECT_EQ(to_string(ContactCause::kAppearedOnRobot), "appeared_on_robot");
  EXPECT_EQ(to_string(ContactCause::kWalkedIntoRobot), "walked_into_robot");
  EXPECT_EQ(to_string(ContactCause::kRobotMovedInto), "robot_moved_into");
  EXPECT_EQ(to_string(ClearanceTo::kObstacle), "obstacle");
  EXPECT_EQ(to_string(ClearanceTo::kPedestrian), "pedestrian");
  EXPECT_EQ(to_string(ClearanceTo::kUser), "user");
}

}  // namespace
}  // namespace cbfstl::sim

// Anticipating people rows: hand-worked values, the skip rule, the growing disc, the
// derivatives against finite differences of the path, a pluggable predictor, and the course
// rows' velocity-obstacle claim against a brute-force closest approach.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "cbfstl/cbf/predicted_people.hpp"
#include "cbfstl/error.hpp"

namespace cbfstl::cbf {
namespace {

using ::testing::HasSubstr;

constexpr double kTol = 1e-12;
constexpr double kRobotRadius = 0.3;
// D = person radius 0.25 + robot radius 0.3 + safety margin 0.2.
constexpr double kClearance = 0.25 + kRobotRadius + 0.2;

AnticipationSettings straight(double horizon, double spread) {
  AnticipationSettings s;
  s.horizon = horizon;
  s.step = horizon > 0.0 ? horizon : 0.5;  // one segment
  s.spread = spread;
  s.row = AnticipationRow::kPath;
  return s;
}

AnticipationSettings course(double horizon) {
  AnticipationSettings s = straight(horizon, 0.0);
  s.row = AnticipationRow::kCourse;
  return s;
}

int write_one(const PredictedPeopleTerm& term, const Eigen::Vector2d& robot, const Person& person,
              BarrierSample& out, const Eigen::Vector2d& velocity = Eigen::Vector2d::Zero()) {
  const std::array<Person, 1> people{person};
  TermInput input;
  input.x << robot.x(), robot.y(), 0.3;
  input.velocity = velocity;
  input.people = people;
  std::array<BarrierSample, 64> samples;
  const int written = term.write(input, samples);
  if (written > 0) out = samples[0];
  return written;
}

TEST(PredictedPeopleTerm, PersonWalkingAtTheRobotPutsItOnThePath) {
  const PredictedPeopleTerm term(straight(2.0, 0.0), {}, kRobotRadius);
  EXPECT_EQ(term.max_rows(), 64);
  // Walking along x at 1 m/s from (0, 0); the robot 1.5 m ahead and 0.5 m to the side: the
  // nearest path point is (1.5, 0), reached after 1.5 s.
  BarrierSample s;
  ASSERT_EQ(write_one(term, {1.5, 0.5}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 1);
  EXPECT_NEAR(s.h, 0.5 - kClearance, kTol);
  EXPECT_NEAR(s.dh_dx(0), 0.0, kTol);
  EXPECT_NEAR(s.dh_dx(1), 1.0, kTol);
  EXPECT_EQ(s.dh_dx(2), 0.0);
  EXPECT_NEAR(s.dh_dt, 0.0, kTol);  // the path slides along itself
}

TEST(PredictedPeopleTerm, ClearanceLeavesTheHardRowFeasibleWhereThePersonPasses) {
  // With the hard rows' gain k = 2 and the person at 1.6 m/s, the row keeps the robot
  // sqrt(D^2 + (1.6 / 2)^2) off the path, the lateral distance at which a standing robot's
  // hard row 2 d ddot <= k (d^2 - D^2) holds all along the person's pass.
  const double gain = 2.0;
  const PredictedPeopleTerm term(straight(2.0, 0.0), {}, kRobotRadius, gain);
  const Person walker{{0.0, 0.0}, {1.6, 0.0}, 0.25};
  const double pass = std::sqrt(kClearance * kClearance + 0.8 * 0.8);
  BarrierSample s;
  ASSERT_EQ(write_one(term, {1.5, 0.5}, walker, s), 1);
  EXPECT_NEAR(s.h, 0.5 - pass, kTol);
  // The claim itself: at lateral distance `pass` the hard row's demand along the pass,
  // d ddot - k/2 (d^2 - D^2) with the robot standing, never exceeds 0.
  double worst = -1e9;
  for (double a = -3.0; a <= 3.0; a += 1e-3) {  // the person's along-track offset
    const double d2 = a * a + pass * pass;
    const double closing = -1.6 * a;  // d ddot = (p - o) . (-v_o) for a robot at (0, pass)
    worst = std::max(worst, closing - 0.5 * gain * (d2 - kClearance * kClearance));
  }
  EXPECT_LE(worst, 1e-9);
  // Nearer than that, the pass makes the hard row ask more than standing gives.
  const double nearer = pass - 0.05;
  const double a = -1.6 / gain;  // approaching, where the margin is smallest
  EXPECT_GT(-1.6 * a - 0.5 * gain * (a * a + nearer * nearer - kClearance * kClearance), 0.0);
}

TEST(PredictedPeopleTerm, NoRowWhereTheNearestPointIsThePersonItself) {
  const PredictedPeopleTerm term(straight(2.0, 0.3), {}, kRobotRadius);
  BarrierSample s;
  // Walking away from the robot, and standing still: the hard row says it all.
  EXPECT_EQ(write_one(term, {-2.0, 0.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 0);
  EXPECT_EQ(write_one(term, {2.0, 0.0}, Person{{0.0, 0.0}, {0.0, 0.0}, 0.25}, s), 0);
  // Horizon 0 switches the term off.
  const PredictedPeopleTerm off(straight(0.0, 0.3), {}, kRobotRadius);
  EXPECT_EQ(off.max_rows(), 0);
  EXPECT_EQ(write_one(off, {2.0, 0.0}, Person{{0.0, 0.0}, {-1.0, 0.0}, 0.25}, s), 0);
}

TEST(PredictedPeopleTerm, SpreadGrowsTheDiscAlongThePath) {
  // Spread 0.5 at 1 m/s: the disc grows by 0.5 m/s, and the worst point moves later than the
  // perpendicular foot. Robot at (1, 1),
  // person along x at 1 m/s over 2 s: minimise sqrt(1 + (s - 1)^2) - 0.5 s over [0, 2].
  const PredictedPeopleTerm term(straight(2.0, 0.5), {}, kRobotRadius);
  BarrierSample s;
  ASSERT_EQ(write_one(term, {1.0, 1.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 1);
  double best = 1e9;
  for (int i = 0; i <= 200000; ++i) {
    const double t = 2.0 * i / 200000.0;
    best = std::min(best, std::hypot(1.0 - t, 1.0) - 0.5 * t);
  }
  EXPECT_NEAR(s.h, best - kClearance, 1e-9);
  EXPECT_LT(s.h, 1.0 - kClearance - 0.5);  // below the no-spread value minus half the growth
}

TEST(PredictedPeopleTerm, OnThePathItStepsToThePersonsLeft) {
  const PredictedPeopleTerm term(straight(2.0, 0.0), {}, kRobotRadius);
  BarrierSample s;
  ASSERT_EQ(write_one(term, {1.0, 0.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 1);
  EXPECT_NEAR(s.h, -kClearance, kTol);
  EXPECT_NEAR(s.dh_dx(0), 0.0, kTol);
  EXPECT_NEAR(s.dh_dx(1), 1.0, kTol);  // +y is the left of a person walking along +x
}

TEST(PredictedPeopleTerm, DerivativesMatchFiniteDifferences) {
  const PredictedPeopleTerm term(straight(2.0, 0.3), {}, kRobotRadius);
  const Person person{{0.2, -0.4}, {0.9, 0.35}, 0.25};
  const Eigen::Vector2d robot(1.3, 0.6);
  BarrierSample s;
  ASSERT_EQ(write_one(term, robot, person, s), 1);
  constexpr double kStep = 1e-6;
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector2d plus = robot;
    Eigen::Vector2d minus = robot;
    plus(axis) += kStep;
    minus(axis) -= kStep;
    BarrierSample a;
    BarrierSample b;
    ASSERT_EQ(write_one(term, plus, person, a), 1);
    ASSERT_EQ(write_one(term, minus, person, b), 1);
    EXPECT_NEAR(s.dh_dx(axis), (a.h - b.h) / (2 * kStep), 1e-6) << "axis " << axis;
  }
  // Time: the person (and its path) a step later.
  Person later = person;
  later.position += kStep * person.velocity;
  Person earlier = person;
  earlier.position -= kStep * person.velocity;
  BarrierSample a;
  BarrierSample b;
  ASSERT_EQ(write_one(term, robot, later, a), 1);
  ASSERT_EQ(write_one(term, robot, earlier, b), 1);
  EXPECT_NEAR(s.dh_dt, (a.h - b.h) / (2 * kStep), 1e-6);
}

/// A predictor that knows the person will turn: it goes along +y after the first step.
class TurningPredictor final : public PeoplePredictor {
 public:
  void predict(const Person& person, double /*t*/, double step,
               std::span<Eigen::Vector2d> out) const noexcept override {
    for (std::size_t k = 0; k < out.size(); ++k) {
      out[k] = person.position + Eigen::Vector2d(step, static_cast<double>(k) * step);
    }
  }
};

TEST(PredictedPeopleTerm, AsksThePredictorItIsGiven) {
  AnticipationSettings settings;
  settings.horizon = 2.0;
  settings.step = 0.5;
  settings.spread = 0.0;
  settings.row = AnticipationRow::kPath;
  PredictedPeopleTerm term(settings, {}, kRobotRadius);
  const Person person{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  BarrierSample s;
  // Constant velocity: the robot at (0.5, 1.5) is 1.5 m off the straight path, 0.75 m off a
  // collision course: the row is raised by 4 x 0.75.
  ASSERT_EQ(write_one(term, {0.5, 1.5}, person, s), 1);
  EXPECT_NEAR(s.h, 0.75 + 3.0, kTol);
  // Turning: the path reaches (0.5, 1.5) itself at its last point.
  const TurningPredictor turning;
  term.set_predictor(&turning);
  ASSERT_EQ(write_one(term, {0.5, 1.5}, person, s), 1);
  EXPECT_NEAR(s.h, -kClearance, kTol);
  term.set_predictor(nullptr);  // back to constant velocity
  ASSERT_EQ(write_one(term, {0.5, 1.5}, person, s), 1);
  EXPECT_NEAR(s.h, 0.75 + 3.0, kTol);
}

TEST(PredictedPeopleTerm, OnlyPeopleOnACollisionCourseGetARow) {
  const PredictedPeopleTerm term(straight(2.0, 0.0), {}, kRobotRadius);
  // A person crossing 2 m ahead along +y at 1 m/s, 1 m below the robot's line.
  const Person crossing{{2.0, -1.0}, {0.0, 1.0}, 0.25};
  BarrierSample s;
  // Standing, the robot is 0 m from the person's path after 1 s: a row.
  ASSERT_EQ(write_one(term, {2.0, 0.0}, crossing, s), 1);
  EXPECT_NEAR(s.h, -kClearance, kTol);
  // Driving on along +x at 1.5 m/s it has nearly passed when the person crosses: the closest
  // approach, 0.31 s in, is 0.83 m, 0.08 m above the clearance, which raises the row by 4x.
  ASSERT_EQ(write_one(term, {2.0, 0.0}, crossing, s, {1.5, 0.0}), 1);
  const double miss = std::hypot(-1.5 / 3.25, -1.0 + 1.0 / 3.25) - kClearance;
  EXPECT_NEAR(s.h, -kClearance + 4.0 * miss, 1e-9);
  // 2 m further on, the person crosses far behind it (1.49 m off course): no row.
  EXPECT_EQ(write_one(term, {4.0, 0.0}, crossing, s, {1.5, 0.0}), 0);
  // Driving into the crossing at the person's pace, it is: a row.
  EXPECT_EQ(write_one(term, {1.0, 0.0}, crossing, s, {1.0, 0.0}), 1);
}

// --- Course rows (the default) ----------------------------------------------------------

// By how much a robot at p moving at v and a person at q walking at w stay clear of the
// clearance within the horizon, by brute force over time.
double brute_margin(const Eigen::Vector2d& p, const Eigen::Vector2d& v, const Eigen::Vector2d& q,
                    const Eigen::Vector2d& w, double horizon) {
  double best = 1e9;
  for (int i = 0; i <= 300000; ++i) {
    const double t = horizon * i / 300000.0;
    best = std::min(best, ((p + t * v) - (q + t * w)).norm());
  }
  return best - kClearance;
}

TEST(PredictedPeopleTerm, CourseRowAsksTheChangeThatClearsThePersonByTheClosestApproach) {
  const double horizon = 3.0;
  const PredictedPeopleTerm term(course(horizon), {}, kRobotRadius);
  // Walking along x at 1 m/s at a robot standing 2 m ahead, 0.3 m to the side: they come
  // nearest after 2 s, 0.3 m apart, 0.45 m inside the clearance.
  const Person walker{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  const Eigen::Vector2d robot(2.0, 0.3);
  BarrierSample s;
  ASSERT_EQ(write_one(term, robot, walker, s), 1);
  const double margin = 0.3 - kClearance;
  const double lead = 2.0;
  const double urgency = horizon / lead;
  EXPECT_NEAR(s.h, urgency * margin / lead, kTol);
  EXPECT_NEAR(s.dh_dx(0), 0.0, kTol);
  EXPECT_NEAR(s.dh_dx(1), urgency, kTol);  // sideways, away from the walker's line
  EXPECT_EQ(s.dh_dx(2), 0.0);
  EXPECT_NEAR(s.dh_dt, 0.0, kTol);  // linearised at the robot's velocity: standing
  // The claim behind it: a velocity change dv along n moves the closest approach by lead dv.
  const Eigen::Vector2d n(0.0, 1.0);
  constexpr double kDv = 1e-5;
  const Eigen::Vector2d none = Eigen::Vector2d::Zero();
  const double slope = (brute_margin(robot, kDv * n, walker.position, walker.velocity, horizon) -
                        brute_margin(robot, none, walker.position, walker.velocity, horizon)) /
                       kDv;
  EXPECT_NEAR(slope, lead, 1e-3);
  // The change the row asks at gain 1 (n.v >= -h / urgency) clears it to second order.
  const double asked = -margin / lead;
  EXPECT_NEAR(brute_margin(robot, asked * n, walker.position, walker.velocity, horizon), 0.0, 0.05);
}

TEST(PredictedPeopleTerm, CourseRowWeighsASoonerContactMore) {
  const double horizon = 3.0;
  const PredictedPeopleTerm term(course(horizon), {}, kRobotRadius);
  const Person walker{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  BarrierSample later;
  BarrierSample sooner;
  ASSERT_EQ(write_one(term, {2.0, 0.3}, walker, later), 1);   // nearest in 2 s
  ASSERT_EQ(write_one(term, {1.0, 0.3}, walker, sooner), 1);  // in 1 s
  // Twice the change asked (the same miss in half the time), and the row scaled by twice the
  // urgency: its slack costs twice as much per unit.
  EXPECT_NEAR(sooner.h / sooner.dh_dx(1), 2.0 * later.h / later.dh_dx(1), kTol);
  EXPECT_NEAR(sooner.dh_dx(1), 2.0 * later.dh_dx(1), kTol);
}

TEST(PredictedPeopleTerm, AheadOfAWalkerTheCourseRowStepsOffItsLineNotOnAhead) {
  const PredictedPeopleTerm term(course(3.0), {}, kRobotRadius);
  // The walker along +x at 1 m/s; the robot 3 m ahead, 1 m to its right, crossing its line at
  // 0.5 m/s: nearest after 2.8 s at offset e = (0.2, 0.4), ahead of the walker. The row points
  // straight off the walker's line (+y), not along e, and asks the change that clears e's
  // margin counted by how much of a sideways step goes into it (0.4 / ||e||).
  const Person walker{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  BarrierSample s;
  ASSERT_EQ(write_one(term, {3.0, -1.0}, walker, s, {0.0, 0.5}), 1);
  const double miss = std::hypot(0.2, 0.4);
  const double lead = 2.8;
  const double urgency = 3.0 / lead;
  EXPECT_NEAR(s.dh_dx(0), 0.0, 1e-9);
  EXPECT_NEAR(s.dh_dx(1), urgency, 1e-9);
  EXPECT_NEAR(s.h, urgency * (miss - kClearance) / (0.4 / miss) / lead, 1e-9);
  EXPECT_NEAR(s.dh_dt, -urgency * 0.5, 1e-9);
}

TEST(PredictedPeopleTerm, AWalkerCatchingUpFromBehindGetsASidewaysRowBeforeTheContact) {
  // The defaults: 3 s horizon, 0.25 rad spread. The robot at its 1 m/s cap along +x; a
  // walker 3 m behind it, 0.2 m to its right, at 1.5 m/s the same way: it closes at 0.5 m/s
  // and reaches the clearance after (3 - sqrt(D^2 - 0.2^2)) / 0.5 = 4.55 s, beyond the horizon.
  AnticipationSettings settings;
  settings.row = AnticipationRow::kCourse;
  const PredictedPeopleTerm term(settings, {}, kRobotRadius);
  const Eigen::Vector2d robot(0.0, 0.0);
  const Eigen::Vector2d cap(1.0, 0.0);
  const double horizon = settings.horizon;
  const double contact = (3.0 - std::sqrt(kClearance * kClearance - 0.2 * 0.2)) / 0.5;
  ASSERT_GT(contact, horizon);
  BarrierSample s;
  ASSERT_EQ(write_one(term, robot, Person{{-3.0, -0.2}, {1.5, 0.0}, 0.25}, s, cap), 1);
  // Nearest within the horizon at its end, the robot then 1.5 m ahead and 0.2 m to the left
  // of the walker; the walker's disc has grown by spread * 1.5 m/s * 3 s, so they meet.
  const double miss = std::hypot(1.5, 0.2);
  const double margin = miss - (kClearance + settings.spread * 1.5 * horizon);
  ASSERT_LT(margin, 0.0);
  // Sideways (+y, off the walker's line on the robot's side), nothing along it: running on
  // ahead at the cap cannot clear a walker faster than the cap. The row binds now, 4.55 s
  // before the contact, and asks 0.24 m/s sideways, which the robot can give keeping
  // 0.97 m/s forward.
  EXPECT_NEAR(s.dh_dx(0), 0.0, 1e-9);
  EXPECT_NEAR(s.dh_dx(1), 1.0, 1e-9);  // urgency horizon / lead = 1
  // The sideways step counts as the header's minimum alignment, 0.5 (0.2 / ||e|| = 0.13).
  EXPECT_NEAR(s.h, margin / 0.5 / horizon, 1e-9);
  EXPECT_LT(s.h, 0.0);
  EXPECT_NEAR(s.dh_dt, 0.0, 1e-9);  // -n . v0: the robot's velocity has no sideways part
  // A walker slower than the robot behind it falls back: no row.
  EXPECT_EQ(write_one(term, robot, Person{{-3.0, -0.2}, {0.8, 0.0}, 0.25}, s, cap), 0);
}

TEST(PredictedPeopleTerm, CourseRowsForMovingRobotsStandingPeopleAndDeadOnCourses) {
  const PredictedPeopleTerm term(course(3.0), {}, kRobotRadius);
  BarrierSample s;
  // Dead on course: pass on the walker's left (+y for a walker along +x).
  ASSERT_EQ(write_one(term, {2.0, 0.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 1);
  EXPECT_NEAR(s.dh_dx(0), 0.0, kTol);
  EXPECT_GT(s.dh_dx(1), 0.0);
  // A robot driving at 1 m/s at a standing person 2 m ahead, 0.2 m to its left: a row that
  // steers it right, round the person on the side it is already on; dh/dt = -n.v0 = 0.
  ASSERT_EQ(write_one(term, {0.0, 0.0}, Person{{2.0, 0.2}, {0.0, 0.0}, 0.25}, s, {1.0, 0.0}), 1);
  EXPECT_NEAR(s.dh_dx(0), 0.0, kTol);
  EXPECT_LT(s.dh_dx(1), 0.0);
  EXPECT_NEAR(s.dh_dt, 0.0, kTol);
  // Moving apart, or nearest now: no row (the hard row holds the present).
  EXPECT_EQ(write_one(term, {-2.0, 0.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 0);
  // Clear of the course by more than 1 m: no row.
  EXPECT_EQ(write_one(term, {2.0, 2.0}, Person{{0.0, 0.0}, {1.0, 0.0}, 0.25}, s), 0);
}

TEST(PredictedPeopleTerm, CourseRowChangesSmoothlyAsTheRobotMoves) {
  // A walker passing just beside a slow robot, its disc growing (spread 0.25): the margin
  // with the growth is nearly as small at the start of the path as later, and a row that
  // took its time from whichever is smaller jumped between the two (lead 0.1 s and 0.5 s:
  // h 5x apart) and reversed the command every step. Over 2 m of robot positions in 1 mm
  // steps the row must change by millimetres' worth, not jump.
  AnticipationSettings settings;  // the defaults: 3 s, 0.5 s steps, spread 0.25
  const PredictedPeopleTerm term(settings, {}, kRobotRadius);
  const Person walker{{0.0, 0.0}, {1.14, -0.05}, 0.25};
  const Eigen::Vector2d v0(0.0, -0.06);
  double last_h = 0.0;
  bool have_last = false;
  double largest_jump = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const Eigen::Vector2d robot(-1.0 + 1e-3 * i, -0.94);
    BarrierSample s;
    if (write_one(term, robot, walker, s, v0) != 1) {
      have_last = false;
      continue;
    }
    if (have_last) largest_jump = std::max(largest_jump, std::abs(s.h - last_h));
    last_h = s.h;
    have_last = true;
  }
  EXPECT_LT(largest_jump, 0.05);
}

// People walking abreast along -x at 1.2 m/s, 0.9 m apart at lateral offsets `lanes` (the
// robot, 0.6 m wide with 0.2 m margins each side, cannot pass between two of them), 3 m ahead
// of the robot, which is at lateral offset `robot_y` driving at them at 0.5 m/s.
template <std::size_t N>
std::array<BarrierSample, N> abreast_rows(bool groups, const std::array<double, N>& lanes,
                                          double robot_y, int& written) {
  AnticipationSettings settings = course(3.0);
  settings.groups = groups;
  const PredictedPeopleTerm term(settings, {}, kRobotRadius);
  std::array<Person, N> people;
  for (std::size_t i = 0; i < N; ++i) people[i] = Person{{3.0, lanes[i]}, {-1.2, 0.0}, 0.25};
  TermInput input;
  input.x << 0.0, robot_y, 0.0;
  input.velocity = Eigen::Vector2d(0.5, 0.0);
  input.people = people;
  std::array<BarrierSample, 64> samples;
  written = term.write(input, samples);
  std::array<BarrierSample, N> rows;
  std::copy_n(samples.begin(), N, rows.begin());
  return rows;
}

TEST(PredictedPeopleTerm, AGroupWalkingAbreastIsPassedOnOneSide) {
  // Each row alone points to the robot's side of its own walker's line: the upper walker's
  // down, the lower one's up, into each other's path. As a group, both send the robot round
  // the band's nearer edge (up: the band is [-1.2, 1.2], the robot at 0.1), the upper
  // walker's row asking the whole crossing: from 0.1 to its disc's far edge 0.45 + 0.75.
  const std::array<double, 2> lanes{0.45, -0.45};
  int written = 0;
  const auto alone = abreast_rows(false, lanes, 0.1, written);
  ASSERT_EQ(written, 2);
  EXPECT_LT(alone[0].dh_dx(1), 0.0);
  EXPECT_GT(alone[1].dh_dx(1), 0.0);
  const auto together = abreast_rows(true, lanes, 0.1, written);
  ASSERT_EQ(written, 2);
  const double lead = 3.0 / 1.7;  // 3 m closing at 0.5 + 1.2 m/s
  const double urgency = 3.0 / lead;
  EXPECT_NEAR(together[0].dh_dx(0), 0.0, 1e-9);
  EXPECT_NEAR(together[0].dh_dx(1), urgency, 1e-9);
  EXPECT_NEAR(together[0].h, urgency * -(0.35 + kClearance) / lead, 1e-9);
  // The lower walker's row already pointed up; its margin (0.55 - 0.75) is the same.
  EXPECT_NEAR(together[1].dh_dx(1), urgency, 1e-9);
  EXPECT_NEAR(together[1].h, alone[1].h, 1e-9);
}

TEST(PredictedPeopleTerm, AGroupsRowFadesInAsTheMemberThreatens) {
  // Three abreast (band [-1.65, 1.65]); the robot above the middle, so the group sends it up,
  // across the top walker's line. Moved up from 0.05 to 0.6 in 1 mm steps, the robot goes
  // from clearing the top walker (below its disc) to threatening it: the top walker's row
  // must turn from "you clear me" to "cross my line" without a jump, its share of the
  // group's row fading in over its first 0.25 m of threat (a switch at margin 0 jumped by
  // the whole crossing, 1.5 m, and reversed the command).
  const std::array<double, 3> lanes{0.9, 0.0, -0.9};
  double largest_jump = 0.0;
  BarrierSample last;
  bool have_last = false;
  for (int i = 0; i <= 550; ++i) {
    int written = 0;
    const auto rows = abreast_rows(true, lanes, 0.05 + 1e-3 * i, written);
    ASSERT_EQ(written, 3);
    if (have_last) {
      largest_jump = std::max(
          {largest_jump, std::abs(rows[0].h - last.h), (rows[0].dh_dx - last.dh_dx).norm()});
    }
    last = rows[0];
    have_last = true;
  }
  EXPECT_LT(largest_jump, 0.05);
  EXPECT_GT(last.dh_dx(1), 0.0);  // at 0.6: up, across the top walker's line
}

TEST(AnticipationSettings, RejectsBadValuesNamingTheField) {
  AnticipationSettings s;
  s.horizon = -1.0;
  try {
    s.validate();
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("anticipation.horizon = -1"));
  }
  s = AnticipationSettings{};
  s.spread = std::nan("");
  EXPECT_THROW(s.validate(), Error);
  s = AnticipationSettings{};
  s.horizon = 10.0;
  s.step = 0.1;  // 100 points
  try {
    s.validate();
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("anticipation.step = 0.1"));
  }
}

}  // namespace
}  // namespace cbfstl::cbf

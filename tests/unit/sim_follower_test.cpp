// The user model: slot geometry by hand, convergence, falling behind, the speed limit and
// seeded noise.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/follower.hpp"

namespace cbfstl::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.02;

FollowerSettings quiet() {
  FollowerSettings s;
  s.velocity_noise = 0.0;
  return s;
}

TEST(Follower, SlotIsBehindOrBesideTheRobot) {
  FollowerSettings s;
  const model::State robot(1.0, 2.0, kPi / 2.0);  // facing +y
  const Follower behind(s);
  EXPECT_NEAR(behind.slot(robot).x(), 1.0, 1e-12);
  EXPECT_NEAR(behind.slot(robot).y(), 0.8, 1e-12);
  s.slot_bearing = kPi / 2.0;  // on the robot's left, i.e. world -x
  const Follower beside(s);
  EXPECT_NEAR(beside.slot(robot).x(), -0.2, 1e-12);
  EXPECT_NEAR(beside.slot(robot).y(), 2.0, 1e-12);
}

TEST(Follower, ConvergesToTheSlotOfAStandingRobot) {
  FollowerState start;
  start.position = Eigen::Vector2d(-4.0, 3.0);
  Follower user(quiet(), start);
  std::mt19937 rng(7);
  const model::State robot(0.0, 0.0, 0.0);
  for (int k = 0; k < 1500; ++k) user.step(robot, kDt, rng);  // 30 s
  EXPECT_NEAR(user.state().position.x(), -1.2, 1e-6);
  EXPECT_NEAR(user.state().position.y(), 0.0, 1e-6);
  EXPECT_LT(user.state().velocity.norm(), 1e-6);
}

TEST(Follower, TrailsAMovingRobotByTheProportionalLag) {
  // Robot at constant 1 m/s along +x: in steady state the user walks at 1 m/s, so the command
  // k (slot - p) equals 1 m/s and the user trails the slot by v / k = 1 / 1.5 m.
  Follower user(quiet());
  std::mt19937 rng(7);
  for (int k = 0; k < 2500; ++k) user.step(model::State(k * kDt, 0.0, 0.0), kDt, rng);
  const double robot_x = 2500 * kDt;
  EXPECT_NEAR(robot_x - user.state().position.x(), 1.2 + 1.0 / 1.5, 1e-3);
  EXPECT_NEAR(user.state().velocity.x(), 1.0, 1e-3);
  EXPECT_NEAR(user.state().heading, 0.0, 1e-9);
}

TEST(Follower, FallsBehindARobotFasterThanItsSpeedLimit) {
  Follower user(quiet());
  std::mt19937 rng(7);
  const double robot_speed = 2.0;  // > max_speed = 1.3
  for (int k = 0; k < 500; ++k) user.step(model::State(robot_speed * k * kDt, 0.0, 0.0), kDt, rng);
  // After 10 s the user can have covered at most 13 m; the robot is at 20 m.
  EXPECT_LE(user.state().position.x(), 1.3 * 10.0 + 1e-9);
  EXPECT_GT(robot_speed * 500 * kDt - user.state().position.x(), 7.0);
}

TEST(Follower, NeverExceedsItsSpeedLimit) {
  FollowerSettings s;
  s.velocity_noise = 1.0;  // noise large enough to push the command past the limit
  s.reaction_time = 0.1;
  Follower user(s);
  std::mt19937 rng(99);
  double top_speed = 0.0;
  for (int k = 0; k < 3000; ++k) {
    // A robot jumping around keeps the command saturated most of the time.
    const double t = k * kDt;
    user.step(model::State(5.0 * std::sin(t), 5.0 * std::cos(0.7 * t), t), kDt, rng);
    top_speed = std::max(top_speed, user.state().velocity.norm());
  }
  EXPECT_LE(top_speed, s.max_speed * (1.0 + 1e-12));
  EXPECT_GT(top_speed, 0.99 * s.max_speed);  // the limit was actually reached
}

TEST(Follower, ReactionLagDelaysTheResponse) {
  // From rest with the slot far away the command saturates at v_max at once; the velocity
  // follows v_max (1 - exp(-t / tau)): after tau it is at 63 %.
  Follower user(quiet());
  std::mt19937 rng(1);
  const model::State robot(100.0, 0.0, kPi);                // slot at (101.2, 0)
  for (int k = 0; k < 20; ++k) user.step(robot, kDt, rng);  // 0.4 s = tau
  EXPECT_NEAR(user.state().velocity.x(), 1.3 * (1.0 - std::exp(-1.0)), 1e-12);
  // Position: v_max (t - tau (1 - exp(-t / tau))).
  EXPECT_NEAR(user.state().position.x(), 1.3 * (0.4 - 0.4 * (1.0 - std::exp(-1.0))), 1e-12);
}

std::vector<Eigen::Vector2d> noisy_path(std::uint32_t seed) {
  Follower user{FollowerSettings{}};
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector2d> path;
  for (int k = 0; k < 500; ++k) {
    user.step(model::State(0.5 * k * kDt, 0.0, 0.0), kDt, rng);
    path.push_back(user.state().position);
  }
  return path;
}

TEST(Follower, NoiseIsSeeded) {
  EXPECT_EQ(noisy_path(42), noisy_path(42));
  const auto a = noisy_path(42);
  const auto b = noisy_path(43);
  EXPECT_GT((a.back() - b.back()).norm(), 1e-3);
}

TEST(Follower, NoiseHasItsStationaryStandardDeviation) {
  FollowerSettings s;
  s.velocity_noise = 0.2;
  s.noise_correlation_time = 0.5;
  FollowerState start;
  start.position = Eigen::Vector2d(-1.2, 0.0);
  Follower user(s, start);
  std::mt19937 rng(2024);
  double sum_sq = 0.0;
  const int steps = 100000;  // 2000 s, about 2000 independent noise samples
  for (int k = 0; k < steps; ++k) {
    user.step(model::State::Zero(), kDt, rng);
    sum_sq += user.state().noise.squaredNorm();
  }
  const double std_per_axis = std::sqrt(sum_sq / (2.0 * steps));
  EXPECT_NEAR(std_per_axis, 0.2, 0.02);
}

TEST(Follower, StandardNormalHasUnitMoments) {
  std::mt19937 rng(5);
  double sum = 0.0;
  double sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.01);
}

TEST(Follower, SettingsAreValidated) {
  FollowerSettings s;
  s.max_speed = 0.0;
  try {
    Follower user(s);
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "follower.max_speed = 0: must be > 0");
  }
  s = FollowerSettings{};
  s.reaction_time = -0.1;
  EXPECT_THROW(Follower{s}, Error);
}

}  // namespace
}  // namespace cbfstl::sim

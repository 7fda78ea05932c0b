#pragma once
// Closed-loop test harness for the controller: a plant integrator, a simple user follower and
// a seeded random world. Test code only; the simulator proper lives in the sim module.

#include <random>
#include <vector>

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::test {

/// x(t + dt) under the constant input u (zero-order hold), by RK4 with `substeps` steps.
model::State integrate(const model::RobotModel& model, const model::State& x, const model::Input& u,
                       double dt, int substeps = 4);

/// A pedestrian walking at constant velocity.
struct Walker {
  cbf::Person person;
  [[nodiscard]] cbf::Person at(double t) const;
};

/// A user that heads for a slot `distance` behind the robot (along the robot's -x axis
/// rotated by `bearing_offset`), with first-order lag, a speed limit and seeded noise.
struct Follower {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double distance = 1.2;                    // [m]
  double bearing = 3.14159265358979323846;  // slot bearing in the robot frame [rad]
  double gain = 1.5;                        // [1/s]
  double max_speed = 1.3;                   // [m/s]
  double noise = 0.05;                      // velocity noise std [m/s]

  /// Moves for dt with the current (observed) velocity, then picks the next velocity
  /// toward the slot of the robot at its new state `robot`.
  void advance(const model::State& robot, double dt, std::mt19937& rng);
  [[nodiscard]] cbf::User observe() const { return {position, velocity}; }
};

/// A random world: discs between start and goal, walkers crossing the path.
struct RandomWorld {
  model::State start = model::State::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  cbf::StaticObstacles obstacles;
  std::vector<Walker> walkers;
};

/// Draws a world whose start and goal are clear of every disc by `clearance`.
RandomWorld make_random_world(std::mt19937& rng, int num_discs, int num_walkers, double clearance);

}  // namespace cbfstl::test

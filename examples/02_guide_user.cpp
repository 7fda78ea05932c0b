// Guide a user: the robot heads for a goal while the user, who follows on its own, stays
// inside the robot's field of view (a 90-degree sector behind it).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cbfstl/cbfstl.hpp"

int main() {
  using namespace cbfstl;
  const model::Omni3 robot;
  control::ControllerSettings settings;
  settings.sampling_period = 0.02;
  settings.fov.width = std::numbers::pi / 2.0;  // beta
  settings.fov.bearing = std::numbers::pi;      // psi_c: the user walks behind
  control::Controller controller(robot, {}, settings);

  cbf::ReachGoalBarrierSettings task;
  task.goal = Eigen::Vector2d(0.0, 6.0);  // to the robot's left: it must turn to keep the user
  task.gamma0 = 0.3 - 6.0 - 0.5;
  task.rate = 0.1;
  cbf::ReachGoalBarrier barrier(task);
  controller.set_stl_barrier(&barrier);

  model::State x(0.0, 0.0, 0.0);
  Eigen::Vector2d user(-1.2, 0.0);  // behind the robot
  Eigen::Vector2d user_velocity = Eigen::Vector2d::Zero();
  const double dt = 0.02;
  int in_view = 0;
  int steps = 0;
  control::StepResult result;
  for (int k = 0; k < 2000; ++k, ++steps) {
    control::Observation obs;
    obs.time = k * dt;
    obs.state = x;
    obs.user = cbf::User{user, user_velocity};
    controller.step(obs, result);
    const Eigen::Vector2d q = cbf::FieldOfViewTerm::relative_position(x, user);
    in_view += q.x() < 0.0 && std::abs(q.y()) <= std::abs(q.x()) ? 1 : 0;
    x += dt * robot.state_derivative(x, result.input);
    // The user walks toward a point 1.2 m behind the robot, at most 1.2 m/s.
    const Eigen::Vector2d slot =
        x.head<2>() - 1.2 * Eigen::Vector2d(std::cos(x.z()), std::sin(x.z()));
    user_velocity = 1.5 * (slot - user);
    if (user_velocity.norm() > 1.2) user_velocity *= 1.2 / user_velocity.norm();
    user += dt * user_velocity;
  }
  const double distance = (x.head<2>() - task.goal).norm();
  const double ratio = static_cast<double>(in_view) / steps;
  std::printf("guide_user: final distance %.3f m, user in view %.1f%% of the time\n", distance,
              100.0 * ratio);
  return distance < task.epsilon && ratio > 0.99 ? 0 : 1;
}

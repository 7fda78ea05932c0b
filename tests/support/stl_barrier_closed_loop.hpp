#pragma once
// Closed-loop runs of the controller enforcing a compiled specification: the plant is the
// model's exact zero-order-hold flow (RobotModel::integrate), the user (if any) walks to a
// slot 1.2 m behind the robot with first-order lag and a speed limit (deterministic).

#include <vector>

#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/trace.hpp"

namespace cbfstl::stl::testing {

struct ClosedLoopOptions {
  BarrierSettings barrier;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< robot [x, y, theta]
  Eigen::Vector2d user_start{-1.0, 0.0};            ///< [m]
  double duration = 20.0;                           ///< [s]
  double period = 0.02;                             ///< T [s]
};

struct ClosedLoopRun {
  Trace trace;  ///< columns robot.x, robot.y, robot.theta, user.x, user.y
  /// Smallest B over the steps whose STL row needed no slack (slack <= 1e-9).
  double min_barrier_unrelaxed = 1e300;
  int rows = 0;            ///< steps with an STL row
  int relaxed_steps = 0;   ///< steps whose STL row needed slack > 1e-9
  double max_speed = 0.0;  ///< largest planar speed [m/s]
  std::vector<TaskStatus> final_status;
};

ClosedLoopRun run_closed_loop(const model::RobotModel& model, const Specification& spec,
                              const ClosedLoopOptions& options);

}  // namespace cbfstl::stl::testing

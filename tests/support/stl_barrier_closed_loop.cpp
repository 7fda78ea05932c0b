#include "support/stl_barrier_closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/sim/spec_barrier.hpp"

namespace cbfstl::stl::testing {

namespace {
constexpr double kSlackTolerance = 1e-9;
}  // namespace

ClosedLoopRun run_closed_loop(const model::RobotModel& model, const Specification& spec,
                              const ClosedLoopOptions& options) {
  SpecificationBarrier barrier(spec, options.barrier);
  sim::SpecBarrier provider(barrier);
  control::ControllerSettings settings;
  settings.max_speed = options.barrier.max_speed;
  settings.enable_fov = false;
  control::Controller controller(model, cbf::StaticObstacles{}, settings);
  controller.set_stl_barrier(&provider);

  const int steps = static_cast<int>(std::lround(options.duration / options.period)) + 1;
  std::vector<double> times;
  std::vector<std::vector<double>> columns(5);
  ClosedLoopRun run;
  model::State x = options.start;
  cbf::User user{options.user_start, Eigen::Vector2d::Zero()};
  control::StepResult result;
  for (int k = 0; k < steps; ++k) {
    const double t = k * options.period;
    times.push_back(t);
    const double values[5] = {x.x(), x.y(), x.z(), user.position.x(), user.position.y()};
    for (int c = 0; c < 5; ++c) columns[c].push_back(values[c]);

    control::Observation observation;
    observation.time = t;
    observation.state = x;
    observation.user = user;
    controller.step(observation, result);
    const control::TermReport& stl = result.term(control::TermKind::kStl);
    if (stl.rows > 0) {
      ++run.rows;
      // Slack at the solver's round-off level (1e-16) is not a relaxation.
      if (result.stl_slack > kSlackTolerance) {
        ++run.relaxed_steps;
      } else {
        run.min_barrier_unrelaxed = std::min(run.min_barrier_unrelaxed, stl.min_barrier);
      }
    }
    run.max_speed = std::max(run.max_speed, result.planar_speed);

    const model::State next = model.integrate(x, result.input, options.period);
    // The user heads for the slot 1.2 m behind the robot (lag 1/1.5 s, at most 1.3 m/s).
    const Eigen::Vector2d slot =
        next.head<2>() - 1.2 * Eigen::Vector2d(std::cos(next.z()), std::sin(next.z()));
    Eigen::Vector2d v = 1.5 * (slot - user.position);
    if (v.norm() > 1.3) v *= 1.3 / v.norm();
    user.position += user.velocity * options.period;
    user.velocity = v;
    x = next;
  }
  run.trace = Trace({"robot.x", "robot.y", "robot.theta", "user.x", "user.y"}, std::move(times),
                    std::move(columns));
  for (int i = 0; i < barrier.num_tasks(); ++i) run.final_status.push_back(barrier.status(i));
  return run;
}

}  // namespace cbfstl::stl::testing

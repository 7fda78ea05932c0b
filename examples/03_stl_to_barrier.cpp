// From a specification to the controller and back: parse an STL specification, compile it
// into the time-varying barrier B(x, t) the controller enforces (sim::SpecBarrier is the
// adapter), drive the robot with it, then check the recorded run with the offline monitor.
#include <cstdio>
#include <vector>

#include "cbfstl/cbfstl.hpp"

int main() {
  using namespace cbfstl;
  // The names the specification may use besides robot and user: a place and a region.
  stl::Vocabulary names;
  names.add_place("Door", stl::Place{Eigen::Vector2d(4.0, 0.0), std::nullopt});
  names.add_region("WetFloor", stl::Region{{{1.5, 0.4}, {2.5, 0.4}, {2.5, 1.5}, {1.5, 1.5}}});
  // Reach the door within 20 s; never step on the wet floor (a hard row of its own).
  const stl::Specification spec = stl::parse_specification(
      "eventually[0,20] (dist(robot, Door) < 0.3) and always (in(robot, WetFloor) < 0)", names);

  const model::Omni3 robot;
  control::ControllerSettings settings;
  settings.enable_fov = false;  // nobody to guide here
  settings.sampling_period = 0.02;
  stl::BarrierSettings compile;
  compile.max_speed = settings.max_speed;  // the ramps are paced by the speed cap
  stl::SpecificationBarrier barrier(spec, compile);
  sim::SpecBarrier row(barrier);  // the specification clock starts at t = 0
  control::Controller controller(robot, {}, settings);
  controller.set_stl_barrier(&row);

  model::State x(0.0, 0.0, 0.0);
  control::StepResult result;
  std::vector<double> times;
  std::vector<std::vector<double>> columns(3);  // robot.x, robot.y, robot.theta
  const double dt = settings.sampling_period;
  for (int k = 0; k * dt <= 20.0; ++k) {
    times.push_back(k * dt);
    for (int c = 0; c < 3; ++c) columns[c].push_back(x[c]);
    control::Observation obs;
    obs.time = k * dt;
    obs.state = x;
    controller.step(obs, result);
    if (result.status == control::StepStatus::kInvalidInput) return 1;
    x = robot.integrate(x, result.input, dt);
  }

  // What the controller's task switches concluded, and what the monitor says of the run.
  bool tasks_met = true;
  for (int i = 0; i < barrier.num_tasks(); ++i) {
    const stl::TaskPhase phase = barrier.status(i).phase;
    tasks_met = tasks_met && phase != stl::TaskPhase::kFailed;
    std::printf("task %d `%s`: %s\n", i, barrier.task(i).text.c_str(),
                phase == stl::TaskPhase::kSatisfied ? "satisfied"
                : phase == stl::TaskPhase::kFailed  ? "failed"
                                                    : "still active");
  }
  const stl::Trace trace({"robot.x", "robot.y", "robot.theta"}, std::move(times),
                         std::move(columns));
  const double rho = stl::robustness(spec.formula, trace);
  std::printf("stl_to_barrier: robustness of the run %.3f (%s)\n", rho,
              stl::satisfied(rho) ? "satisfied" : "violated");
  // Exit status tells the test runner whether the example did what it says.
  return tasks_met && stl::satisfied(rho) ? 0 : 1;
}

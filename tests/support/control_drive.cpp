#include "support/control_drive.hpp"

#include "support/control_closed_loop.hpp"

namespace cbfstl::test {

int steps_before(double seconds, double period) {
  int k = 0;
  while (k * period < seconds) ++k;
  return k;
}

int steps_through(double seconds, double period) {
  int k = 0;
  while (k * period <= seconds) ++k;
  return k;
}

model::State drive(control::Controller& controller, model::State x, const DriveSettings& settings,
                   const Observe& observe, const Record& record) {
  const model::RobotModel& robot = controller.model();
  control::StepResult result;
  for (int k = 0; k < settings.steps; ++k) {
    control::Observation obs;
    obs.time = k * settings.period;
    obs.state = x;
    if (observe) observe(k, obs);
    controller.step(obs, result);
    x = settings.plant == Plant::kRk4 ? integrate(robot, x, result.input, settings.period)
                                      : robot.integrate(x, result.input, settings.period);
    if (record) record(result, x);
  }
  return x;
}

}  // namespace cbfstl::test

#include "cbfstl/control/setting_warnings.hpp"

#include "common/number_format.hpp"

namespace cbfstl::control {

std::vector<std::string> setting_warnings(const ControllerSettings& settings,
                                          const model::RobotModel& model) {
  std::vector<std::string> warnings;
  const double wheels = model::max_planar_speed(model);
  if (settings.max_speed > wheels) {
    warnings.push_back(
        "controller.max_speed = " + cbfstl::internal::format_value(settings.max_speed) +
        ": above the " + cbfstl::internal::format_number(wheels, 3) +
        " m/s the robot's wheel limits allow; the robot moves at most that fast "
        "and its margins and deadlines are sized for it");
  }
  return warnings;
}

}  // namespace cbfstl::control

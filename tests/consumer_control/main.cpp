// Links cbfstl::control alone and runs one controller step.
#include <cstdio>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/version.hpp"

int main() {
  const cbfstl::model::Omni3 robot;
  cbfstl::control::ControllerSettings settings;
  settings.enable_fov = false;
  cbfstl::control::Controller controller(robot, {}, settings);
  cbfstl::control::StepResult result;
  controller.step(cbfstl::control::Observation{}, result);
  std::printf("cbfstl %s control: %s\n", cbfstl::kVersion.data(),
              cbfstl::control::to_string(result.status).data());
  return result.status == cbfstl::control::StepStatus::kSolved ? 0 : 1;
}

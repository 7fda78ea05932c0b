// Links the installed library and runs one controller step.
#include <cbfstl/cbfstl.hpp>
#include <cstdio>

int main() {
  const cbfstl::model::Omni3 robot;
  cbfstl::control::ControllerSettings settings;
  settings.enable_fov = false;
  cbfstl::control::Controller controller(robot, {}, settings);
  cbfstl::control::StepResult result;
  controller.step(cbfstl::control::Observation{}, result);
  std::printf("cbfstl %s: %s\n", cbfstl::kVersion.data(),
              cbfstl::control::to_string(result.status).data());
  return result.status == cbfstl::control::StepStatus::kSolved ? 0 : 1;
}

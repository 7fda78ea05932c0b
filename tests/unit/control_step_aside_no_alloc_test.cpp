// The fallback's step aside (docs/design/controller.md "Stepping aside") samples and checks its
// candidates in the controller's own storage: count every operator new across steps that
// take it.

#include <gtest/gtest.h>

#include <array>

#include "allocation_counter.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/single_integrator.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl::control {
namespace {

TEST(StepAsideNoAlloc, CounterSeesAllocations) {
  const AllocationCounter counter;
  cbfstl::testing::allocate_and_free_probe();
  EXPECT_EQ(counter.count(), 1);
}

TEST(StepAsideNoAlloc, SteppingAsideDoesNotAllocate) {
  const model::SingleIntegrator robot;
  ControllerSettings settings;
  settings.enable_fov = false;
  settings.max_speed = 1.0;
  Controller controller(robot, {}, settings);
  // A slow walker coming at the robot from the left with the user on its right, as in
  // control_step_aside_test, placed afresh each step.
  std::array<cbf::Person, 1> walker{};
  model::State x = model::State::Zero();
  StepResult result;
  int stepped_aside = 0;
  long allocations = -1;
  {
    const AllocationCounter counter;
    for (int k = 0; k < 200; ++k) {
      Observation obs;
      obs.time = 0.02 * k;
      obs.state = x;
      walker[0] = {x.head<2>() + Eigen::Vector2d(-0.8, 0.0), Eigen::Vector2d(0.5, 0.0)};
      obs.people = walker;
      obs.user = cbf::User{x.head<2>() + Eigen::Vector2d(0.9, 0.0), Eigen::Vector2d::Zero()};
      controller.step(obs, result);
      stepped_aside += result.fallback == Fallback::kSteppedAside ? 1 : 0;
      x = robot.integrate(x, result.input, 0.02);
    }
    allocations = counter.count();
  }
  EXPECT_GT(stepped_aside, 0);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace cbfstl::control

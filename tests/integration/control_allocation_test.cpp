// Proves the control step allocates nothing: global operator new is counted (the counting
// allocator of tests/support/counting/) across 10,000 steps after a warm-up, with obstacles,
// people, the user, the FOV rows and an STL barrier.
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/omni3.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl {
namespace {

TEST(ControlAllocation, StepAllocatesNothingAfterWarmUp) {
  const model::Omni3 robot;
  cbf::StaticObstacles world;
  world.discs.push_back({Eigen::Vector2d(3.0, 0.5), 0.4});
  world.segments.push_back({Eigen::Vector2d(-5.0, 2.5), Eigen::Vector2d(10.0, 2.5)});
  world.polygons.push_back(cbf::ConvexPolygon{
      {Eigen::Vector2d(5.0, -2.0), Eigen::Vector2d(6.0, -2.0), Eigen::Vector2d(5.5, -1.0)}});
  control::ControllerSettings settings;
  settings.sampling_period = 0.02;
  settings.people.max_people = 4;  // 6 people below: the nearest-people path runs too
  control::Controller controller(robot, world, settings);
  cbf::ReachGoalBarrierSettings goal;
  goal.goal = Eigen::Vector2d(8.0, 0.0);
  goal.gamma0 = -9.0;
  cbf::ReachGoalBarrier barrier(goal);
  controller.set_stl_barrier(&barrier);

  std::vector<cbf::Person> people;
  for (int j = 0; j < 6; ++j) {
    people.push_back({Eigen::Vector2d(2.0 + j, -1.5 + 0.5 * j), Eigen::Vector2d(0.0, 0.3)});
  }
  control::Observation obs;
  obs.user = cbf::User{Eigen::Vector2d(-1.2, 0.0), Eigen::Vector2d(0.2, 0.0)};
  obs.people = people;
  control::StepResult result;

  auto run = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      obs.time = 0.02 * k;
      obs.state = model::State(0.01 * k, 0.001 * k, 0.0005 * k);
      obs.user->position.x() = obs.state.x() - 1.2;
      controller.step(obs, result);
    }
  };
  run(100);  // warm-up
  long allocations = -1;
  {
    const AllocationCounter counter;
    run(10000);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << "operator new called during control steps";
  EXPECT_TRUE(result.input.allFinite());

  // The counter itself works (a test that cannot fail proves nothing).
  const AllocationCounter counter;
  cbfstl::testing::allocate_and_free_probe();
  EXPECT_EQ(counter.count(), 1);
}

TEST(ControlAllocation, StandstillEscapeAllocatesNothing) {
  // Two people close the way to the goal: the robot stands, the detector fires and the
  // escape probes the free space and leads it round, all inside the counted steps.
  const model::Omni3 robot;
  control::ControllerSettings settings;
  settings.enable_fov = false;
  control::Controller controller(robot, {}, settings);
  cbf::ReachGoalBarrierSettings goal;
  goal.goal = Eigen::Vector2d(4.0, 0.0);
  goal.gamma0 = -4.0;
  goal.rate = 0.5;
  cbf::ReachGoalBarrier barrier(goal);
  controller.set_stl_barrier(&barrier);
  const std::vector<cbf::Person> people = {{Eigen::Vector2d(1.5, 0.5), Eigen::Vector2d::Zero()},
                                           {Eigen::Vector2d(1.5, -0.5), Eigen::Vector2d::Zero()}};
  control::Observation obs;
  obs.people = people;
  control::StepResult result;
  controller.step(obs, result);  // warm-up: the first step sizes nothing, but be fair
  int escaping = 0;
  long allocations = -1;
  {
    const AllocationCounter counter;
    for (int k = 1; k < 1500; ++k) {
      obs.time = 0.02 * k;
      obs.state = robot.integrate(obs.state, result.input, 0.02);
      controller.step(obs, result);
      escaping += result.escaping ? 1 : 0;
    }
    allocations = counter.count();
  }
  EXPECT_GT(escaping, 0) << "the scene must make the robot escape";
  EXPECT_EQ(allocations, 0) << "operator new called during control steps";
}

}  // namespace
}  // namespace cbfstl

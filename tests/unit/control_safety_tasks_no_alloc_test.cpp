// A controller step with hard safety tasks (their rows, the soft row without them, the
// fallback and its report of a relaxed task) must not allocate: count every operator new.

#include <gtest/gtest.h>

#include <array>

#include "allocation_counter.hpp"
#include "cbfstl/control/controller.hpp"
#include "cbfstl/stl/vocabulary.hpp"
#include "support/control_spec_controller.hpp"

using cbfstl::testing::AllocationCounter;

namespace cbfstl::control {
namespace {

TEST(SafetyTasksNoAlloc, CounterSeesAllocations) {
  const AllocationCounter counter;
  cbfstl::testing::allocate_and_free_probe();
  EXPECT_EQ(counter.count(), 1);
}

TEST(SafetyTasksNoAlloc, StepsWithHardSafetyRowsDoNotAllocate) {
  // Two hard tasks (the corridor's far end, a keep-out disc round C) and a reach task to A.
  stl::Vocabulary places;
  places.add_place("A", stl::Place{Eigen::Vector2d(2.0, 0.0), std::nullopt});
  places.add_place("C", stl::Place{Eigen::Vector2d(-1.0, 1.0), std::nullopt});
  places.add_region("Corridor", stl::Region{{{-1.0, -1.0}, {6.0, -1.0}, {6.0, 1.0}, {-1.0, 1.0}}});
  test::SpecController spec(test::compile_specification(
      "eventually[0,12] (dist(robot, A) < 0.3) and always (in(robot, Corridor) < 5) "
      "and always (dist(robot, C) > 0.5)",
      places));
  ASSERT_EQ(spec.barrier().hard_tasks().size(), 2u);
  Controller& controller = spec.controller();
  const model::RobotModel& robot = controller.model();
  // People closing in from both sides now and then, so that the fallback runs too.
  std::array<cbf::Person, 2> crowd{};
  model::State x = model::State::Zero();
  StepResult result;
  int hard_rows = 0;
  int fallbacks = 0;
  long allocations = -1;
  {
    const AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) {
      Observation obs;
      obs.time = 0.02 * k;
      obs.state = x;
      if (k % 100 == 50) {
        crowd[0] = {x.head<2>() + Eigen::Vector2d(-0.8, 0.0), Eigen::Vector2d(1.5, 0.0), 0.25};
        crowd[1] = {x.head<2>() + Eigen::Vector2d(0.8, 0.0), Eigen::Vector2d(-1.5, 0.0), 0.25};
        obs.people = crowd;
      }
      controller.step(obs, result);
      hard_rows += result.term(TermKind::kSafetyTasks).rows;
      fallbacks += result.fallback != Fallback::kNone ? 1 : 0;
      x = robot.integrate(x, result.input, 0.02);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(hard_rows, 0);
  EXPECT_GT(fallbacks, 0);
}

}  // namespace
}  // namespace cbfstl::control

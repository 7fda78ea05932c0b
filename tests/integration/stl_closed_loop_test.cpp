// The controller enforcing compiled specifications in closed loop with both robot models.
// For every run:
//   - the offline monitor's robustness of the whole specification on the recorded trace is
//     >= r - 1e-6 (the margin r, up to the barrier tolerance);
//   - B >= -1e-6 at every step whose STL row needed no slack, and no step needed slack;
//   - every task ended satisfied (or, for stay tasks still running, is active);
//   - the planar speed stays under v_max.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/stl/monitor.hpp"
#include "support/stl_barrier_closed_loop.hpp"
#include "support/stl_barrier_fixtures.hpp"

namespace cbfstl::stl {
namespace {

using testing::ClosedLoopOptions;
using testing::ClosedLoopRun;

struct Case {
  const char* name;
  const char* spec;
  double duration;
  BarrierPolicy policy;
};

const Case kCases[] = {
    {"reach", "eventually[0,12] (dist(robot, A) < 0.3)", 14.0, BarrierPolicy::kAnytime},
    {"reach_lindemann", "eventually[0,12] (dist(robot, A) < 0.3)", 14.0, BarrierPolicy::kLindemann},
    {"stay", "always[5,10] (dist(robot, A) < 0.5)", 12.0, BarrierPolicy::kAnytime},
    {"stay_lindemann", "always[5,10] (dist(robot, A) < 0.5)", 12.0, BarrierPolicy::kLindemann},
    {"reach_then_stay",
     "eventually[0,12] (dist(robot, A) < 0.3) and always[12,20] (dist(robot, A) < 0.5)", 22.0,
     BarrierPolicy::kAnytime},
    {"sequence",
     "eventually[0,12] (dist(robot, A) < 0.3) and eventually[15,30] (dist(robot, B) < 0.3)", 32.0,
     BarrierPolicy::kAnytime},
    {"until_corridor", "(in(robot, Corridor) > 0) until[0,20] (dist(robot, A) < 0.3)", 22.0,
     BarrierPolicy::kAnytime},
    {"until_user", "(dist(robot, user) < 2.5) until[0,20] (dist(robot, B) < 0.3)", 22.0,
     BarrierPolicy::kAnytime},
};

class StlClosedLoop : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

TEST_P(StlClosedLoop, SpecificationIsSatisfiedWithMarginAndTheBarrierStaysNonNegative) {
  const auto& [c, omni] = GetParam();
  std::unique_ptr<model::RobotModel> model;
  if (omni) {
    model = std::make_unique<model::Omni3>();
  } else {
    model = std::make_unique<model::SingleIntegrator>();
  }
  ClosedLoopOptions options;
  options.barrier.policy = c.policy;
  options.duration = c.duration;
  const Specification spec = testing::parse_barrier_spec(c.spec);
  const ClosedLoopRun run = testing::run_closed_loop(*model, spec, options);

  const double r = options.barrier.margin;
  EXPECT_GE(robustness(spec.formula, run.trace), r - 1e-6) << c.spec;
  EXPECT_GT(run.rows, 0);
  EXPECT_EQ(run.relaxed_steps, 0);
  EXPECT_GE(run.min_barrier_unrelaxed, -1e-6);
  EXPECT_LE(run.max_speed, options.barrier.max_speed + 1e-6);
  for (std::size_t i = 0; i < run.final_status.size(); ++i) {
    EXPECT_EQ(run.final_status[i].phase, TaskPhase::kSatisfied) << "task " << i;
  }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<Case, bool>>& info) {
  return std::string(std::get<0>(info.param).name) +
         (std::get<1>(info.param) ? "_omni3" : "_single_integrator");
}

INSTANTIATE_TEST_SUITE_P(Specs, StlClosedLoop,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Bool()),
                         case_name);

}  // namespace
}  // namespace cbfstl::stl

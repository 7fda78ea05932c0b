#pragma once
// The closed loop the controller's unit tests drive: observe, step, record, advance the plant.
// One loop, so that the tests differ only in what the robot sees and what they measure.

#include <functional>

#include "cbfstl/control/controller.hpp"

namespace cbfstl::test {

/// How the plant advances over one hold period.
enum class Plant {
  kRk4,    ///< test::integrate (RK4, 4 substeps): for models whose motion turns (Omni3)
  kModel,  ///< the model's own RobotModel::integrate
};

struct DriveSettings {
  double period = 0.02;  ///< hold period [s]
  int steps = 0;         ///< controller steps
  Plant plant = Plant::kRk4;
};

/// Steps k = 0, 1, ... with k * period < seconds.
[[nodiscard]] int steps_before(double seconds, double period);
/// Steps k = 0, 1, ... with k * period <= seconds.
[[nodiscard]] int steps_through(double seconds, double period);

/// What the robot sees at step k besides the time and its state (the user, people).
using Observe = std::function<void(int k, control::Observation& obs)>;
/// What a test measures: the step's result and the state the plant reached with it.
using Record = std::function<void(const control::StepResult& result, const model::State& next)>;

/// Runs `controller` from `x`: step k observes time k * period, the state, and what `observe`
/// (may be empty) adds to a fresh Observation; `record` (may be empty) sees each result and the
/// state it led to. Returns the final state.
model::State drive(control::Controller& controller, model::State x, const DriveSettings& settings,
                   const Observe& observe, const Record& record);

}  // namespace cbfstl::test

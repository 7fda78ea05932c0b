#pragma once
// A single integrator's controller driven by a compiled specification, hard safety tasks
// included: the set-up the safety-task tests share. The FOV rows are off (no user) and the
// sampled-data margin is sized for a 50 Hz loop.

#include <string_view>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/sim/spec_barrier.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::test {

/// The hold period SpecController's margin is sized for [s].
inline constexpr double kSpecControllerPeriod = 0.02;

/// `text` parsed against `vocabulary` and compiled with the hard-safety rule `rule`.
[[nodiscard]] stl::SpecificationBarrier compile_specification(
    std::string_view text, const stl::Vocabulary& vocabulary,
    stl::HardSafety rule = stl::HardSafety::kAuto);

/// Owns the barrier, its provider and the controller that points at both (hence not copyable).
class SpecController {
 public:
  explicit SpecController(stl::SpecificationBarrier barrier);
  SpecController(const SpecController&) = delete;
  SpecController& operator=(const SpecController&) = delete;

  [[nodiscard]] control::Controller& controller() noexcept { return controller_; }
  [[nodiscard]] const stl::SpecificationBarrier& barrier() const noexcept { return barrier_; }

 private:
  model::SingleIntegrator robot_;
  stl::SpecificationBarrier barrier_;
  sim::SpecBarrier provider_;
  control::Controller controller_;
};

}  // namespace cbfstl::test

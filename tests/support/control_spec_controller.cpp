#include "support/control_spec_controller.hpp"

#include <utility>

#include "cbfstl/stl/parser.hpp"

namespace cbfstl::test {
namespace {

control::ControllerSettings spec_controller_settings() {
  control::ControllerSettings settings;
  settings.enable_fov = false;
  settings.sampling_period = kSpecControllerPeriod;
  return settings;
}

}  // namespace

stl::SpecificationBarrier compile_specification(std::string_view text,
                                                const stl::Vocabulary& vocabulary,
                                                stl::HardSafety rule) {
  stl::BarrierSettings settings;
  settings.hard_safety = rule;
  return stl::SpecificationBarrier(stl::parse_specification(text, vocabulary), settings);
}

SpecController::SpecController(stl::SpecificationBarrier barrier)
    : barrier_(std::move(barrier)),
      provider_(barrier_),
      controller_(robot_, {}, spec_controller_settings()) {
  controller_.set_stl_barrier(&provider_);
}

}  // namespace cbfstl::test

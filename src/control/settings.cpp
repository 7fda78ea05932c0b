#include "cbfstl/control/settings.hpp"

#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "model/format.hpp"

namespace cbfstl::control {
namespace {

void require_positive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw Error(std::string("controller.") + field + " = " + model::internal::format_number(value) +
                ": must be a finite number > 0");
  }
}

void require_non_negative(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw Error(std::string("controller.") + field + " = " + model::internal::format_number(value) +
                ": must be a finite number >= 0");
  }
}

}  // namespace

void ControllerSettings::validate() const {
  require_positive("input_weight", input_weight);
  require_non_negative("nominal_weight", nominal_weight);
  require_non_negative("smoothing_weight", smoothing_weight);
  require_positive("stl_gain", stl_gain);
  require_positive("obstacle_gain", obstacle_gain);
  require_positive("person_gain", person_gain);
  require_positive("fov_gain", fov_gain);
  require_positive("anticipation_gain", anticipation_gain);
  require_non_negative("fov_margin", fov_margin);
  require_positive("max_speed", max_speed);
  require_non_negative("sampling_period", sampling_period);
  require_positive("stl_slack_linear_weight", stl_slack_linear_weight);
  require_positive("stl_slack_quadratic_weight", stl_slack_quadratic_weight);
  require_positive("fov_slack_linear_weight", fov_slack_linear_weight);
  require_positive("fov_slack_quadratic_weight", fov_slack_quadratic_weight);
  require_positive("anticipation_slack_linear_weight", anticipation_slack_linear_weight);
  require_positive("anticipation_slack_quadratic_weight", anticipation_slack_quadratic_weight);
  obstacles.validate();
  people.validate();
  anticipation.validate();
  fov.validate();
  liveness.validate();
  solver.validate();
}

}  // namespace cbfstl::control

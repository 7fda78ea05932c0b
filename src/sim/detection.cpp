#include "cbfstl/sim/detection.hpp"

#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::sim {
void DetectionSettings::validate() const {
  const cbfstl::internal::SettingCheck check("detection");
  check.positive("range", range);
  check.require(
      std::isfinite(sector_width) && sector_width > 0.0 && sector_width <= 2.0 * std::numbers::pi,
      "sector_width", sector_width, "must be in (0, 2 pi]");
  check.finite("sector_bearing", sector_bearing);
}

Detector::Detector(const DetectionSettings& settings) : settings_(settings) {
  settings_.validate();
}

bool Detector::detectable(const model::State& robot, const Eigen::Vector2d& user) const noexcept {
  const Eigen::Vector2d d = user - robot.head<2>();
  const double distance = d.norm();
  if (!(distance <= settings_.range)) return false;
  if (!settings_.use_sector || distance == 0.0) return true;
  // Bearing of the user relative to the sector centre, wrapped to (-pi, pi].
  const double bearing = std::atan2(d.y(), d.x()) - robot(2) - settings_.sector_bearing;
  const double wrapped = std::remainder(bearing, 2.0 * std::numbers::pi);
  return std::abs(wrapped) <= 0.5 * settings_.sector_width;
}

std::optional<double> Detector::update(double t, const model::State& robot,
                                       const Eigen::Vector2d& user) noexcept {
  if (time_.has_value() || !detectable(robot, user)) return std::nullopt;
  time_ = t;
  return time_;
}

}  // namespace cbfstl::sim

#include "cbfstl/control/liveness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "common/setting_check.hpp"

namespace cbfstl::control {
namespace {

/// Free space is probed this far apart along a direction [m]: less than any clearance a row
/// keeps (a person's is at least the robot's radius), so no disc fits between two probes.
constexpr double kProbeSpacing = 0.25;
/// Under SideRule::kPrefer a direction on the preferred side counts as this much further
/// along the progress: successive escapes keep going round the same way.
constexpr double kSideBonus = 0.5;

bool free_at(const cbf::TermInput& input, const Eigen::Vector2d& point,
             std::span<const cbf::BarrierTerm* const> blockers,
             std::span<cbf::BarrierSample> scratch) noexcept {
  cbf::TermInput probe = input;
  probe.x.head<2>() = point;
  for (const cbf::BarrierTerm* term : blockers) {
    const int written = term->write(probe, scratch);
    for (int j = 0; j < written; ++j) {
      if (!(scratch[static_cast<std::size_t>(j)].h > 0.0)) return false;
    }
  }
  return true;
}

Eigen::Vector2d unit_or_x(const Eigen::Vector2d& v) noexcept {
  const double norm = v.norm();
  return norm > 0.0 && std::isfinite(norm) ? Eigen::Vector2d(v / norm) : Eigen::Vector2d::UnitX();
}

}  // namespace

void LivenessSettings::validate() const {
  const cbfstl::internal::SettingCheck check("controller.liveness");
  check.positive("stop_speed", stop_speed);
  check.positive("detect_time", detect_time);
  check.positive("clear_distance", clear_distance);
  check.positive("escape_speed", escape_speed);
  check.positive("max_escape_time", max_escape_time);
}

int side_of(const Eigen::Vector2d& progress, const Eigen::Vector2d& direction) noexcept {
  constexpr double kStraight = 1e-9;
  const double cross = progress.x() * direction.y() - progress.y() * direction.x();
  return cross > kStraight ? 1 : (cross < -kStraight ? -1 : 0);
}

bool way_is_free(const cbf::TermInput& input, const Eigen::Vector2d& direction,
                 std::span<const cbf::BarrierTerm* const> blockers, double distance,
                 std::span<cbf::BarrierSample> scratch) noexcept {
  const Eigen::Vector2d p = input.x.head<2>();
  const int probes = std::max(1, static_cast<int>(std::ceil(distance / kProbeSpacing)));
  for (int i = 1; i <= probes; ++i) {
    if (!free_at(input, p + (distance * i / probes) * direction, blockers, scratch)) return false;
  }
  return true;
}

bool choose_escape_direction(const cbf::TermInput& input, const Eigen::Vector2d& progress,
                             std::span<const cbf::BarrierTerm* const> blockers, double distance,
                             int side, SideRule rule, std::span<cbf::BarrierSample> scratch,
                             Eigen::Vector2d& direction) noexcept {
  const Eigen::Vector2d ahead = unit_or_x(progress);
  double best = -std::numeric_limits<double>::infinity();
  bool found = false;
  for (int k = 0; k < kEscapeDirections; ++k) {
    // Clockwise from ahead, so that of two equally good directions the right one comes first
    // and is kept.
    const double angle = -2.0 * std::numbers::pi * k / kEscapeDirections;
    const Eigen::Vector2d d(std::cos(angle) * ahead.x() - std::sin(angle) * ahead.y(),
                            std::sin(angle) * ahead.x() + std::cos(angle) * ahead.y());
    const int d_side = side_of(ahead, d);
    if (rule == SideRule::kRequire && d_side != 0 && d_side != side) continue;
    const double bonus =
        rule == SideRule::kPrefer && side != 0 && d_side == side ? kSideBonus : 0.0;
    const double score = ahead.dot(d) + bonus;
    if (score <= best + 1e-12) continue;
    if (!way_is_free(input, d, blockers, distance, scratch)) continue;
    best = score;
    direction = d;
    found = true;
  }
  return found;
}

Liveness::Liveness(const LivenessSettings& settings) : settings_((settings.validate(), settings)) {}

bool Liveness::observe(double t, double planar_speed, bool stl_relaxed) noexcept {
  if (!settings_.enabled || escaping_) return false;
  if (!(planar_speed < settings_.stop_speed) || !stl_relaxed) {
    standing_ = false;
    return false;
  }
  if (!standing_) {
    standing_ = true;
    standing_since_ = t;
  }
  return t - standing_since_ >= settings_.detect_time;
}

void Liveness::start(double t, int side) noexcept {
  escaping_ = true;
  standing_ = false;
  escape_start_ = t;
  side_ = side;
}

bool Liveness::escaping(double t) noexcept {
  if (escaping_ && t - escape_start_ >= settings_.max_escape_time) escaping_ = false;
  return escaping_;
}

void Liveness::reset() noexcept {
  standing_ = false;
  escaping_ = false;
  side_ = 0;
}

}  // namespace cbfstl::control

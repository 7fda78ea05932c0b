#include "cbfstl/sim/social_force.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::sim {
namespace {

// theta is exactly 0 in a perfectly head-on meeting; counting it as "the other on my left"
// makes both step to their right instead of braking into each other for ever.
constexpr double kSideBias = 1e-9;  // [rad]
// Below this |D| (the law's range B = gamma |D| vanishes) the law's limit, zero, is used.
constexpr double kTinyNorm = 1e-12;

double square(double x) noexcept { return x * x; }

// The Moussaid et al. 2009 law for a partner in direction e (unit) at law distance d >= 0,
// with i's velocity relative to the partner.
Eigen::Vector2d moussaid(const SocialForceSettings& s, const Eigen::Vector2d& relative_velocity,
                         const Eigen::Vector2d& e, double d) noexcept {
  const Eigen::Vector2d interaction = s.lambda * relative_velocity + e;
  const double norm = interaction.norm();
  if (!(norm > kTinyNorm)) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d t = interaction / norm;
  const Eigen::Vector2d normal(-t.y(), t.x());
  const double theta = std::atan2(t.x() * e.y() - t.y() * e.x(), t.dot(e));
  const double range = s.gamma * norm;
  const double side = theta + kSideBias >= 0.0 ? 1.0 : -1.0;
  const double magnitude = -s.strength * std::exp(-d / range);
  const double brake = std::exp(-square(s.n_prime * range * theta));
  const double turn = std::exp(-square(s.n * range * theta));
  return magnitude * (brake * t + side * turn * normal);
}

// The law's distance for a surface gap: the centre distance of two calibration-sized people.
double law_distance(double gap) noexcept { return std::max(0.0, gap + 2.0 * kCalibrationRadius); }

// One shape seen through its nearest surface point (gradient: outward unit normal there).
Eigen::Vector2d shape_acceleration(const SocialForceSettings& s, const AgentState& self,
                                   const cbf::DistanceSample& sample) noexcept {
  const double gap = sample.distance - self.radius;
  if (gap > s.cutoff_distance) return Eigen::Vector2d::Zero();
  Eigen::Vector2d a = moussaid(s, self.velocity, -sample.gradient, law_distance(gap));
  a += s.wall_strength * std::exp(-std::max(gap, 0.0) / s.wall_range) * sample.gradient;
  if (gap < 0.0) a += s.body_stiffness * (-gap) * sample.gradient;
  return a;
}

}  // namespace

void SocialForceSettings::validate() const {
  const cbfstl::internal::SettingCheck check("social_force");
  check.positive("tau", tau);
  check.non_negative("strength", strength);
  check.positive("gamma", gamma);
  check.non_negative("lambda", lambda);
  check.positive("n", n);
  check.positive("n_prime", n_prime);
  check.non_negative("wall_strength", wall_strength);
  check.positive("wall_range", wall_range);
  check.non_negative("body_stiffness", body_stiffness);
  check.require(std::isfinite(max_speed_factor) && max_speed_factor >= 1.0, "max_speed_factor",
                max_speed_factor, "must be >= 1");
  check.positive("cutoff_distance", cutoff_distance);
  check.positive("arrival_distance", arrival_distance);
  check.non_negative("track_end_slack", track_end_slack);
}

Eigen::Vector2d interaction_acceleration(const SocialForceSettings& settings,
                                         const AgentState& self, const AgentState& other) noexcept {
  const Eigen::Vector2d offset = other.position - self.position;
  const double distance = offset.norm();
  const double gap = distance - self.radius - other.radius;
  if (gap > settings.cutoff_distance) return Eigen::Vector2d::Zero();
  // Two centres at one point: any direction is as good; +x keeps the result deterministic.
  const Eigen::Vector2d e =
      distance > 0.0 ? Eigen::Vector2d(offset / distance) : Eigen::Vector2d::UnitX();
  Eigen::Vector2d a = moussaid(settings, self.velocity - other.velocity, e, law_distance(gap));
  if (gap < 0.0) a -= settings.body_stiffness * (-gap) * e;
  return a;
}

Eigen::Vector2d obstacle_acceleration(const SocialForceSettings& settings, const AgentState& self,
                                      const cbf::StaticObstacles& obstacles) noexcept {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  for (const cbf::Disc& disc : obstacles.discs) {
    a += shape_acceleration(settings, self, cbf::signed_distance(self.position, disc));
  }
  for (const cbf::Segment& segment : obstacles.segments) {
    a += shape_acceleration(settings, self, cbf::signed_distance(self.position, segment));
  }
  for (const cbf::ConvexPolygon& polygon : obstacles.polygons) {
    a += shape_acceleration(settings, self, cbf::signed_distance(self.position, polygon));
  }
  return a;
}

}  // namespace cbfstl::sim

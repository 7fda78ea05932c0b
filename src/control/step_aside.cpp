#include "cbfstl/control/step_aside.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cbfstl::control {

double time_to_contact(const Eigen::Vector2d& offset, const Eigen::Vector2d& relative_velocity,
                       double distance, double horizon) noexcept {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double closing = offset.dot(relative_velocity);  // < 0 while the distance falls
  const double gap = offset.squaredNorm() - distance * distance;
  if (gap <= 0.0) return closing < 0.0 ? 0.0 : kNever;
  const double w2 = relative_velocity.squaredNorm();
  if (!(closing < 0.0) || !(w2 > 0.0)) return kNever;
  // ||offset + w t||^2 = distance^2: w2 t^2 + 2 closing t + gap = 0, the smaller root.
  const double discriminant = closing * closing - w2 * gap;
  if (discriminant < 0.0) return kNever;  // passes by
  const double t = (-closing - std::sqrt(discriminant)) / w2;
  return t <= horizon ? t : kNever;
}

double earliest_contact(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                        std::span<const cbf::Person> people, const cbf::User* user,
                        double robot_radius, double horizon) noexcept {
  double earliest = std::numeric_limits<double>::infinity();
  for (const cbf::Person& person : people) {
    earliest =
        std::min(earliest, time_to_contact(position - person.position, velocity - person.velocity,
                                           person.radius + robot_radius, horizon));
  }
  if (user != nullptr) {
    earliest =
        std::min(earliest, time_to_contact(position - user->position, velocity - user->velocity,
                                           user->radius + robot_radius, horizon));
  }
  return earliest;
}

bool closes_on_someone(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                       std::span<const cbf::Person> people, double clearance) noexcept {
  for (const cbf::Person& person : people) {
    const Eigen::Vector2d offset = position - person.position;
    const double kept = person.radius + clearance;
    if (offset.squaredNorm() < kept * kept && offset.dot(velocity) < 0.0) return true;
  }
  return false;
}

Eigen::Vector2d step_aside_candidate(int index, double reachable_speed) noexcept {
  // The unit directions once: two trigonometric calls per candidate cost more than scoring it.
  static const std::array<Eigen::Vector2d, kStepAsideDirections> kDirections = [] {
    std::array<Eigen::Vector2d, kStepAsideDirections> d;
    for (int k = 0; k < kStepAsideDirections; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kStepAsideDirections;
      d[static_cast<std::size_t>(k)] = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    return d;
  }();
  const auto direction = static_cast<std::size_t>(index % kStepAsideDirections);
  const auto speed = static_cast<std::size_t>(index / kStepAsideDirections);
  return kStepAsideSpeedFractions[speed] * reachable_speed * kDirections[direction];
}

}  // namespace cbfstl::control

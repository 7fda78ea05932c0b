#include "cbfstl/cbf/field_of_view.hpp"

#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::cbf {
namespace {

using cbfstl::internal::format_value;

Eigen::Matrix2d rotation(double angle) noexcept {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// A barrier h(q) with gradient dh/dq, pulled back to the robot state and time through
// q = R^T (p_H - p_R): dq/dp_R = -R^T, dq/dtheta = [q_y, -q_x]^T, dq/dt = R^T pdot_H.
void write_row(double h, const Eigen::RowVector2d& dh_dq, const Eigen::Vector2d& q,
               const Eigen::Matrix2d& rt, const Eigen::Vector2d& user_velocity,
               BarrierSample& s) noexcept {
  const Eigen::RowVector2d dh_dp = -dh_dq * rt;
  s.h = h;
  s.dh_dx << dh_dp(0), dh_dp(1), dh_dq(0) * q.y() - dh_dq(1) * q.x();
  s.dh_dt = dh_dq * (rt * user_velocity);
}

}  // namespace

void FieldOfViewSettings::validate() const {
  const cbfstl::internal::SettingCheck check("fov");
  check.require(std::isfinite(width) && width > 0.0 && width < std::numbers::pi, "width", width,
                "must be in (0, pi)");
  check.finite("bearing", bearing);
  if (!distance_band) return;
  check.positive("min_distance", min_distance);
  check.require(std::isfinite(max_distance) && max_distance > min_distance, "max_distance",
                max_distance, "must be > fov.min_distance = " + format_value(min_distance));
}

FieldOfViewTerm::FieldOfViewTerm(const FieldOfViewSettings& settings) : settings_(settings) {
  settings_.validate();
  const double t = std::tan(settings_.width / 2.0);
  Eigen::Matrix2d a;
  a << t, 1.0, t, -1.0;
  sector_ = -a * rotation(std::numbers::pi - settings_.bearing) / std::sqrt(1.0 + t * t);
}

int FieldOfViewTerm::max_rows() const noexcept { return settings_.distance_band ? 4 : 2; }

Eigen::Vector2d FieldOfViewTerm::relative_position(const model::State& x,
                                                   const Eigen::Vector2d& user) noexcept {
  return rotation(x(2)).transpose() * (user - x.head<2>());
}

Eigen::Vector2d FieldOfViewTerm::relative_velocity(const model::State& x,
                                                   const Eigen::Vector2d& user,
                                                   const Eigen::Vector2d& user_velocity,
                                                   const model::Twist& twist) noexcept {
  const Eigen::Vector2d q = relative_position(x, user);
  Eigen::Matrix<double, 2, 3> m;
  m << -1.0, 0.0, q.y(), 0.0, -1.0, -q.x();
  return rotation(x(2)).transpose() * user_velocity + m * twist;
}

bool FieldOfViewTerm::in_sector(const Eigen::Vector2d& q) const noexcept {
  return ((sector_ * q).array() >= 0.0).all();
}

int FieldOfViewTerm::write(const TermInput& input, std::span<BarrierSample> out) const noexcept {
  if (input.user == nullptr) return 0;
  const Eigen::Matrix2d rt = rotation(input.x(2)).transpose();
  const Eigen::Vector2d q = rt * (input.user->position - input.x.head<2>());
  const Eigen::Vector2d& v = input.user->velocity;
  std::size_t k = 0;
  for (int row = 0; row < 2 && k < out.size(); ++row) {
    write_row(sector_.row(row) * q, sector_.row(row), q, rt, v, out[k++]);
  }
  if (!settings_.distance_band) return static_cast<int>(k);
  const double r = q.norm();
  // ||q|| has no gradient at q = 0; zero is its smallest subgradient (d_min > 0 keeps the robot
  // away from there).
  const Eigen::RowVector2d n =
      r > 0.0 ? Eigen::RowVector2d(q.transpose() / r) : Eigen::RowVector2d::Zero();
  if (k < out.size()) write_row(r - settings_.min_distance, n, q, rt, v, out[k++]);
  if (k < out.size()) write_row(settings_.max_distance - r, -n, q, rt, v, out[k++]);
  return static_cast<int>(k);
}

}  // namespace cbfstl::cbf

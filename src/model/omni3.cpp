#include "cbfstl/model/omni3.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "common/setting_check.hpp"

namespace cbfstl::model {
namespace {

using cbfstl::internal::format_number;

// The wheel layout is rejected when the geometry matrix (rows [-sin a_i, cos a_i, 1]) is this
// badly conditioned: the symmetric 120-degree layout has sqrt(2), and beyond ~100 a wheel-speed
// limit no longer bounds the twist in a usable way (tiny wheel errors become large twists).
constexpr double kMaxGeometryConditionNumber = 100.0;

// Rows [-sin a_i, cos a_i, 1]: the wheel matrix W with the scales r_w and L removed, so its
// conditioning depends on the mounting angles alone.
Eigen::Matrix3d geometry_matrix(const std::array<double, 3>& angles) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    m.row(i) << -std::sin(angles[i]), std::cos(angles[i]), 1.0;
  }
  return m;
}

// Below this |phi| = |omega dt| [rad] the entries of V(phi) come from their Taylor series: the
// first omitted term, phi^8 / 9!, is then below 3e-22, far under double precision.
constexpr double kSeriesThreshold = 1e-2;

}  // namespace

void Omni3Settings::validate() const {
  const cbfstl::internal::SettingCheck check("omni3");
  check.positive("wheel_radius", wheel_radius);
  check.positive("wheel_distance", wheel_distance);
  check.positive("max_wheel_speed", max_wheel_speed);
  for (int i = 0; i < 3; ++i) {
    check.finite("mount_angles[" + std::to_string(i) + "]", mount_angles[i]);
  }
  // Singular values of the geometry matrix are the square roots of the eigenvalues of M^T M.
  const Eigen::Matrix3d m = geometry_matrix(mount_angles);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m.transpose() * m,
                                                             Eigen::EigenvaluesOnly);
  const Eigen::Vector3d squared = eigen.eigenvalues();  // ascending
  const double condition = squared(0) > 0.0 ? std::sqrt(squared(2) / squared(0))
                                            : std::numeric_limits<double>::infinity();
  if (!(condition <= kMaxGeometryConditionNumber)) {
    check.fail("mount_angles",
               "[" + format_number(mount_angles[0]) + ", " + format_number(mount_angles[1]) + ", " +
                   format_number(mount_angles[2]) + "]",
               "wheels nearly parallel or coincident (condition number " +
                   format_number(condition) + " > " + format_number(kMaxGeometryConditionNumber) +
                   ")");
  }
}

Omni3::Omni3(const Omni3Settings& settings) : settings_(settings) {
  settings_.validate();
  for (int i = 0; i < 3; ++i) {
    const double a = settings_.mount_angles[i];
    inverse_.row(i) << -std::sin(a), std::cos(a), settings_.wheel_distance;
  }
  inverse_ /= settings_.wheel_radius;
  // General angles: invert numerically; the closed form only holds for symmetric layouts.
  forward_ = inverse_.inverse();
}

Eigen::Vector3d Omni3::inverse(const Twist& twist) const noexcept { return inverse_ * twist; }

Twist Omni3::forward(const Eigen::Vector3d& wheel_speeds) const noexcept {
  return forward_ * wheel_speeds;
}

State Omni3::drift(const State& /*x*/) const noexcept { return State::Zero(); }

void Omni3::input_matrix(const State& x, InputMatrix& g) const noexcept {
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  g.resize(kStateSize, 3);
  // blkdiag(R(theta), 1) J, written out row by row.
  g.row(0) = c * forward_.row(0) - s * forward_.row(1);
  g.row(1) = s * forward_.row(0) + c * forward_.row(1);
  g.row(2) = forward_.row(2);
}

Twist Omni3::body_twist(const State& /*x*/, const Input& u) const noexcept {
  return forward_ * u.head<3>();
}

State Omni3::integrate(const State& x, const Input& u, double dt) const noexcept {
  const Twist twist = forward_ * u.head<3>();
  const double phi = twist(2) * dt;
  // V(phi) = [[a, -b], [b, a]] with a = sin(phi)/phi and b = (1 - cos(phi))/phi.
  double a = 0.0;
  double b = 0.0;
  if (std::abs(phi) < kSeriesThreshold) {
    const double p2 = phi * phi;
    a = 1.0 - p2 / 6.0 * (1.0 - p2 / 20.0 * (1.0 - p2 / 42.0));
    b = phi / 2.0 * (1.0 - p2 / 12.0 * (1.0 - p2 / 30.0 * (1.0 - p2 / 56.0)));
  } else {
    const double half = std::sin(0.5 * phi);
    a = std::sin(phi) / phi;
    b = 2.0 * half * half / phi;  // 1 - cos(phi) = 2 sin^2(phi/2), free of cancellation
  }
  // Displacement in the body frame at the start of the step, then rotated into the world.
  const double dx_b = (a * twist(0) - b * twist(1)) * dt;
  const double dy_b = (b * twist(0) + a * twist(1)) * dt;
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  return State(x(0) + c * dx_b - s * dy_b, x(1) + s * dx_b + c * dy_b, x(2) + phi);
}

Input Omni3::input_lower() const noexcept { return Input::Constant(3, -settings_.max_wheel_speed); }

Input Omni3::input_upper() const noexcept { return Input::Constant(3, settings_.max_wheel_speed); }

}  // namespace cbfstl::model

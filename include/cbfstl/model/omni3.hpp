#pragma once
/// \file
/// Three-wheeled omnidirectional base (method.md section 1, Liu et al. 2008 style).
///
/// Wheel i is mounted at body angle a_i with drive direction (-sin a_i, cos a_i). Inverse
/// kinematics per wheel: r_w phidot_i = -sin(a_i) v_bx + cos(a_i) v_by + L omega, i.e.
/// phidot = W twist with W the 3x3 "wheel matrix"; forward kinematics twist = J phidot with
/// J = W^-1. World dynamics: xdot = blkdiag(R(theta), 1) J u, f = 0.

#include <array>
#include <numbers>

#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::model {

struct Omni3Settings {
  /// Wheel radius r_w [m].
  double wheel_radius = 0.05;
  /// Distance from the base centre to each wheel L [m].
  double wheel_distance = 0.18;
  /// Mounting angles a_i of the three wheels in the body frame [rad]; default 30, 150, 270 deg.
  std::array<double, 3> mount_angles{std::numbers::pi / 6.0, 5.0 * std::numbers::pi / 6.0,
                                     3.0 * std::numbers::pi / 2.0};
  /// Wheel angular-velocity limit phidot_max [rad/s]: U = {|phidot_i| <= phidot_max}.
  /// 30 rad/s at r_w = 0.05 m is 1.5 m/s of wheel rim speed, above the default 1 m/s cap.
  double max_wheel_speed = 30.0;

  /// Throws cbfstl::Error naming the field and the value, e.g.
  /// `omni3.wheel_radius = -1: must be > 0`.
  void validate() const;
};

class Omni3 final : public RobotModel {
 public:
  /// Validates the settings (throws cbfstl::Error) and precomputes the kinematic matrices.
  explicit Omni3(const Omni3Settings& settings = {});

  [[nodiscard]] const Omni3Settings& settings() const noexcept { return settings_; }

  /// Wheel speeds [rad/s] for a body twist [m/s, m/s, rad/s] (inverse kinematics).
  [[nodiscard]] Eigen::Vector3d inverse(const Twist& twist) const noexcept;
  /// Body twist for wheel speeds (forward kinematics).
  [[nodiscard]] Twist forward(const Eigen::Vector3d& wheel_speeds) const noexcept;
  /// J: wheel speeds -> body twist.
  [[nodiscard]] const Eigen::Matrix3d& forward_matrix() const noexcept { return forward_; }
  /// W = J^-1: body twist -> wheel speeds.
  [[nodiscard]] const Eigen::Matrix3d& inverse_matrix() const noexcept { return inverse_; }

  [[nodiscard]] int num_inputs() const noexcept override { return 3; }
  [[nodiscard]] std::string_view name() const noexcept override { return "omni3"; }
  [[nodiscard]] State drift(const State& x) const noexcept override;
  void input_matrix(const State& x, InputMatrix& g) const noexcept override;
  /// Exact zero-order-hold flow: constant wheel speeds give a constant body twist
  /// (v_bx, v_by, omega), so the pose moves along the SE(2) exponential
  ///     p' = p + R(theta) V(omega dt) [v_bx, v_by]^T dt,  theta' = theta + omega dt,
  ///     V(phi) = [[sin(phi)/phi, -(1 - cos(phi))/phi], [(1 - cos(phi))/phi, sin(phi)/phi]],
  /// with V's entries taken from their Taylor series for |phi| small (no cancellation).
  [[nodiscard]] State integrate(const State& x, const Input& u, double dt) const noexcept override;
  [[nodiscard]] Twist body_twist(const State& x, const Input& u) const noexcept override;
  [[nodiscard]] Input input_lower() const noexcept override;
  [[nodiscard]] Input input_upper() const noexcept override;

 private:
  Omni3Settings settings_;
  Eigen::Matrix3d inverse_;  // W
  Eigen::Matrix3d forward_;  // J
};

}  // namespace cbfstl::model

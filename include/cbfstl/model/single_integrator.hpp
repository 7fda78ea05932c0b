#pragma once
/// \file
/// Planar single integrator with yaw rate: u = [v_x, v_y, omega] in the world frame, f = 0,
/// g = I. The heading is kept so the field-of-view constraint applies unchanged; it is the
/// comparison model for tests (no wheel kinematics, box limits per component).

#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::model {

struct SingleIntegratorSettings {
  /// Limit on |v_x| and |v_y| [m/s] (the box U; the planar speed cap is a separate cone).
  double max_axis_speed = 2.0;
  /// Limit on |omega| [rad/s].
  double max_yaw_rate = 3.0;

  /// Throws cbfstl::Error naming the field and the value.
  void validate() const;
};

class SingleIntegrator final : public RobotModel {
 public:
  explicit SingleIntegrator(const SingleIntegratorSettings& settings = {});

  [[nodiscard]] const SingleIntegratorSettings& settings() const noexcept { return settings_; }

  [[nodiscard]] int num_inputs() const noexcept override { return 3; }
  [[nodiscard]] std::string_view name() const noexcept override { return "single_integrator"; }
  [[nodiscard]] State drift(const State& x) const noexcept override;
  void input_matrix(const State& x, InputMatrix& g) const noexcept override;
  /// Exact zero-order-hold flow: constant world velocity, x' = x + u dt.
  [[nodiscard]] State integrate(const State& x, const Input& u, double dt) const noexcept override;
  [[nodiscard]] Twist body_twist(const State& x, const Input& u) const noexcept override;
  [[nodiscard]] Input input_lower() const noexcept override;
  [[nodiscard]] Input input_upper() const noexcept override;

 private:
  SingleIntegratorSettings settings_;
};

}  // namespace cbfstl::model

#include "cbfstl/model/single_integrator.hpp"

#include <cmath>
#include <string>

#include "common/setting_check.hpp"

namespace cbfstl::model {

void SingleIntegratorSettings::validate() const {
  const cbfstl::internal::SettingCheck check("single_integrator");
  check.positive("max_axis_speed", max_axis_speed);
  check.positive("max_yaw_rate", max_yaw_rate);
}

SingleIntegrator::SingleIntegrator(const SingleIntegratorSettings& settings) : settings_(settings) {
  settings_.validate();
}

State SingleIntegrator::drift(const State& /*x*/) const noexcept { return State::Zero(); }

void SingleIntegrator::input_matrix(const State& /*x*/, InputMatrix& g) const noexcept {
  g.setIdentity(kStateSize, 3);
}

Twist SingleIntegrator::body_twist(const State& x, const Input& u) const noexcept {
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  // R(theta)^T applied to the world velocity.
  return Twist(c * u(0) + s * u(1), -s * u(0) + c * u(1), u(2));
}

State SingleIntegrator::integrate(const State& x, const Input& u, double dt) const noexcept {
  return x + dt * u.head<3>();
}

Input SingleIntegrator::input_lower() const noexcept {
  Input lower(3);
  lower << -settings_.max_axis_speed, -settings_.max_axis_speed, -settings_.max_yaw_rate;
  return lower;
}

Input SingleIntegrator::input_upper() const noexcept {
  Input upper(3);
  upper << settings_.max_axis_speed, settings_.max_axis_speed, settings_.max_yaw_rate;
  return upper;
}

}  // namespace cbfstl::model

#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::model {

State RobotModel::state_derivative(const State& x, const Input& u) const noexcept {
  InputMatrix g;
  input_matrix(x, g);
  State xdot = drift(x);
  xdot.noalias() += g * u;
  return xdot;
}

State RobotModel::integrate(const State& x, const Input& u, double dt) const noexcept {
  const double h = dt / kIntegrateSubsteps;
  State y = x;
  for (int i = 0; i < kIntegrateSubsteps; ++i) {
    const State k1 = state_derivative(y, u);
    const State k2 = state_derivative(y + 0.5 * h * k1, u);
    const State k3 = state_derivative(y + 0.5 * h * k2, u);
    const State k4 = state_derivative(y + h * k3, u);
    y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y;
}

}  // namespace cbfstl::model

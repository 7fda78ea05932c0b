#include "cbfstl/cbf/speed_cap.hpp"

namespace cbfstl::cbf {

double planar_speed(const model::InputMatrix& g, const model::Input& u) noexcept {
  return (g.topRows<2>() * u).norm();
}

void write_speed_cap(const model::InputMatrix& g, double max_speed, int num_variables,
                     qp::Cone& cone) noexcept {
  const auto m = g.cols();
  cone.C.setZero(2, num_variables);
  cone.C.leftCols(m) = g.topRows<2>();
  cone.c.setZero(2);
  cone.d = max_speed;
}

void write_input_box(const model::RobotModel& model, qp::Vector& lower,
                     qp::Vector& upper) noexcept {
  const int m = model.num_inputs();
  if (lower.size() < m) lower.conservativeResize(m);
  if (upper.size() < m) upper.conservativeResize(m);
  lower.head(m) = model.input_lower();
  upper.head(m) = model.input_upper();
}

}  // namespace cbfstl::cbf

#pragma once
/// \file
/// The exact planar speed cap (method.md section 5) and the input box, written straight into
/// the QP. The paper's ||v_x + v_y|| <= v_max means the planar speed sqrt(v_x^2 + v_y^2); the
/// norm is frame-invariant, so the cap is the second-order cone ||G_xy(x) u|| <= v_max with
/// G_xy the first two rows of g(x). Never a polygon.

#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/qp/problem.hpp"

namespace cbfstl::cbf {

/// Planar speed ||G_xy(x) u|| [m/s] of input u at state x.
[[nodiscard]] double planar_speed(const model::InputMatrix& g, const model::Input& u) noexcept;

/// Writes the cone ||G_xy u|| <= max_speed over the first num_inputs variables of a problem
/// with num_variables variables (the rest, e.g. slacks, get zero columns): C = [G_xy 0],
/// c = 0, d = max_speed [m/s]. Requires g.cols() <= num_variables <= qp::kMaxVariables.
void write_speed_cap(const model::InputMatrix& g, double max_speed, int num_variables,
                     qp::Cone& cone) noexcept;

/// Copies the model's input box into the first num_inputs entries of lower/upper (grown to
/// num_inputs if shorter; the other entries are left as they are).
void write_input_box(const model::RobotModel& model, qp::Vector& lower, qp::Vector& upper) noexcept;

}  // namespace cbfstl::cbf

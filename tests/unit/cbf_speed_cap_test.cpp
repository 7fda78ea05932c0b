#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cbfstl/cbf/speed_cap.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/single_integrator.hpp"

namespace cbfstl::cbf {
namespace {

constexpr double kTol = 1e-12;

TEST(SpeedCap, PlanarSpeedIsFrameInvariant) {
  const model::SingleIntegrator integrator;
  model::InputMatrix g;
  integrator.input_matrix(model::State::Zero(), g);
  model::Input u(3);
  u << 3.0, 4.0, 1.0;
  EXPECT_NEAR(planar_speed(g, u), 5.0, kTol);  // omega does not count

  const model::Omni3 omni;
  const model::Input w = omni.inverse(model::Twist(0.6, 0.8, 0.3));
  for (const double theta : {0.0, 1.0, -2.5}) {
    omni.input_matrix(model::State(1.0, 2.0, theta), g);
    EXPECT_NEAR(planar_speed(g, w), 1.0, kTol) << theta;
  }
}

TEST(SpeedCap, ConeOverInputsWithZeroSlackColumns) {
  const model::Omni3 omni;
  model::InputMatrix g;
  omni.input_matrix(model::State(0.0, 0.0, 0.4), g);
  qp::Cone cone;
  write_speed_cap(g, 1.2, 5, cone);
  ASSERT_EQ(cone.C.rows(), 2);
  ASSERT_EQ(cone.C.cols(), 5);
  EXPECT_EQ(cone.C.leftCols(3), g.topRows(2));
  EXPECT_TRUE(cone.C.rightCols(2).isZero());
  ASSERT_EQ(cone.c.size(), 2);
  EXPECT_TRUE(cone.c.isZero());
  EXPECT_EQ(cone.d, 1.2);
  // ||C z + c|| is the planar speed of the input part of z, whatever the slacks.
  qp::Vector z(5);
  z << omni.inverse(model::Twist(-0.3, 0.4, 2.0)), 7.0, -9.0;
  EXPECT_NEAR((cone.C * z + cone.c).norm(), 0.5, kTol);
}

TEST(SpeedCap, InputBoxLeavesOtherVariables) {
  model::Omni3Settings settings;
  settings.max_wheel_speed = 20.0;
  const model::Omni3 omni(settings);
  qp::Vector lower = qp::Vector::Constant(5, -99.0);
  qp::Vector upper = qp::Vector::Constant(5, 99.0);
  write_input_box(omni, lower, upper);
  EXPECT_EQ(lower.head(3), qp::Vector::Constant(3, -20.0));
  EXPECT_EQ(upper.head(3), qp::Vector::Constant(3, 20.0));
  EXPECT_EQ(lower.tail(2), qp::Vector::Constant(2, -99.0));
  EXPECT_EQ(upper.tail(2), qp::Vector::Constant(2, 99.0));

  const model::SingleIntegrator integrator;
  qp::Vector short_lower(0);
  qp::Vector short_upper(0);
  write_input_box(integrator, short_lower, short_upper);
  ASSERT_EQ(short_lower.size(), 3);
  EXPECT_EQ(short_upper(0), integrator.settings().max_axis_speed);
  EXPECT_EQ(short_lower(2), -integrator.settings().max_yaw_rate);
}

}  // namespace
}  // namespace cbfstl::cbf

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "cbfstl/error.hpp"
#include "cbfstl/model/single_integrator.hpp"

namespace cbfstl::model {
namespace {

using ::testing::HasSubstr;

TEST(SingleIntegrator, IdentityInputMatrixAndBox) {
  SingleIntegratorSettings settings;
  settings.max_axis_speed = 1.5;
  settings.max_yaw_rate = 2.5;
  const SingleIntegrator model(settings);
  EXPECT_EQ(model.num_inputs(), 3);
  EXPECT_EQ(model.name(), "single_integrator");
  InputMatrix g;
  model.input_matrix(State(1.0, 2.0, 0.7), g);
  EXPECT_EQ(g, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(model.drift(State(1.0, 2.0, 0.7)).isZero());
  EXPECT_EQ(model.input_lower(), Eigen::Vector3d(-1.5, -1.5, -2.5));
  EXPECT_EQ(model.input_upper(), Eigen::Vector3d(1.5, 1.5, 2.5));
}

TEST(SingleIntegrator, BodyTwistFacingPlusY) {
  const SingleIntegrator model;
  // Facing world +y, world +x is the body's right-hand side, -y.
  Input u(3);
  u << 1.0, 0.0, 0.5;
  const Twist v = model.body_twist(State(0.0, 0.0, std::numbers::pi / 2.0), u);
  EXPECT_NEAR(v(0), 0.0, 1e-15);
  EXPECT_NEAR(v(1), -1.0, 1e-15);
  EXPECT_EQ(v(2), 0.5);
}

TEST(SingleIntegrator, ValidationNamesFieldAndValue) {
  SingleIntegratorSettings settings;
  settings.max_axis_speed = -2.0;
  try {
    const SingleIntegrator model(settings);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("single_integrator.max_axis_speed = -2: must be > 0"));
  }
  settings = {};
  settings.max_yaw_rate = 0.0;
  EXPECT_THROW(
      {
        try {
          settings.validate();
        } catch (const Error& e) {
          EXPECT_THAT(e.what(), HasSubstr("single_integrator.max_yaw_rate = 0: must be > 0"));
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace cbfstl::model

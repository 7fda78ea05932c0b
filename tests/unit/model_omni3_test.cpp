#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cbfstl/error.hpp"
#include "cbfstl/model/omni3.hpp"

namespace cbfstl::model {
namespace {

using std::numbers::pi;
using ::testing::HasSubstr;

constexpr double kTol = 1e-12;

TEST(Omni3, PureRotationSpinsAllWheelsEqually) {
  const Omni3 omni;
  const Eigen::Vector3d w = omni.inverse(Twist(0.0, 0.0, 2.0));
  // r_w phidot = L omega: 0.18 * 2 / 0.05 = 7.2 rad/s on every wheel.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w(i), 7.2, kTol);
}

TEST(Omni3, PureForwardMotionDefaultAngles) {
  const Omni3 omni;
  // v_bx = 1: phidot_i = -sin(a_i) / r_w with a = 30, 150, 270 deg: -0.5/0.05, -0.5/0.05, 1/0.05.
  const Eigen::Vector3d w = omni.inverse(Twist(1.0, 0.0, 0.0));
  EXPECT_NEAR(w(0), -10.0, kTol);
  EXPECT_NEAR(w(1), -10.0, kTol);
  EXPECT_NEAR(w(2), 20.0, kTol);
  // v_by = 1: phidot_i = cos(a_i) / r_w = sqrt(3)/2/0.05, -sqrt(3)/2/0.05, 0.
  const Eigen::Vector3d s = omni.inverse(Twist(0.0, 1.0, 0.0));
  EXPECT_NEAR(s(0), 10.0 * std::sqrt(3.0), kTol);
  EXPECT_NEAR(s(1), -10.0 * std::sqrt(3.0), kTol);
  EXPECT_NEAR(s(2), 0.0, kTol);
}

TEST(Omni3, ForwardMatrixMatchesSymmetricClosedForm) {
  // Any 120-degree layout: v_bx = (2 r/3) sum(-sin a_i phidot_i), v_by = (2 r/3) sum(cos a_i
  // phidot_i), omega = r/(3L) sum(phidot_i) (method.md section 1).
  for (const double offset : {pi / 6.0, 0.0, 0.4}) {
    Omni3Settings settings;
    settings.wheel_radius = 0.07;
    settings.wheel_distance = 0.21;
    settings.mount_angles = {offset, offset + 2.0 * pi / 3.0, offset + 4.0 * pi / 3.0};
    const Omni3 omni(settings);
    Eigen::Matrix3d closed;
    for (int i = 0; i < 3; ++i) {
      const double a = settings.mount_angles[i];
      closed(0, i) = 2.0 * 0.07 / 3.0 * -std::sin(a);
      closed(1, i) = 2.0 * 0.07 / 3.0 * std::cos(a);
      closed(2, i) = 0.07 / (3.0 * 0.21);
    }
    EXPECT_TRUE(omni.forward_matrix().isApprox(closed, kTol)) << omni.forward_matrix();
    EXPECT_TRUE((omni.inverse_matrix() * omni.forward_matrix()).isIdentity(kTol));
  }
}

TEST(Omni3, InputMatrixRotatesBodyTwistIntoWorld) {
  const Omni3 omni;
  // Facing +y, a body +x twist moves the robot along world +y.
  const State x(1.0, 2.0, pi / 2.0);
  InputMatrix g;
  omni.input_matrix(x, g);
  ASSERT_EQ(g.rows(), 3);
  ASSERT_EQ(g.cols(), 3);
  const Input u = omni.inverse(Twist(1.0, 0.0, 0.5));
  const State xdot = g * u;
  EXPECT_NEAR(xdot(0), 0.0, kTol);
  EXPECT_NEAR(xdot(1), 1.0, kTol);
  EXPECT_NEAR(xdot(2), 0.5, kTol);
  EXPECT_TRUE(omni.state_derivative(x, u).isApprox(xdot, kTol));
  EXPECT_TRUE(omni.body_twist(x, u).isApprox(Twist(1.0, 0.0, 0.5), kTol));
  EXPECT_TRUE(omni.drift(x).isZero());
}

TEST(Omni3, InputBox) {
  Omni3Settings settings;
  settings.max_wheel_speed = 12.5;
  const Omni3 omni(settings);
  EXPECT_EQ(omni.num_inputs(), 3);
  EXPECT_EQ(omni.name(), "omni3");
  EXPECT_EQ(omni.input_lower(), Input::Constant(3, -12.5));
  EXPECT_EQ(omni.input_upper(), Input::Constant(3, 12.5));
}

template <class Mutate>
void expect_error(Mutate mutate, const std::string& message) {
  Omni3Settings settings;
  mutate(settings);
  try {
    const Omni3 omni(settings);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(Omni3, ValidationNamesFieldAndValue) {
  expect_error([](Omni3Settings& s) { s.wheel_radius = -1.0; },
               "omni3.wheel_radius = -1: must be > 0");
  expect_error([](Omni3Settings& s) { s.wheel_distance = 0.0; },
               "omni3.wheel_distance = 0: must be > 0");
  expect_error([](Omni3Settings& s) { s.max_wheel_speed = std::nan(""); },
               "omni3.max_wheel_speed = nan: must be a finite number > 0");
  expect_error(
      [](Omni3Settings& s) { s.mount_angles[1] = std::numeric_limits<double>::infinity(); },
      "omni3.mount_angles[1] = inf: must be finite");
  expect_error(
      [](Omni3Settings& s) {
        s.mount_angles = {0.0, 0.0, pi / 2.0};
      },
      "omni3.mount_angles = [0, 0, 1.5708]: wheels nearly parallel or coincident");
  // Coincident modulo 2 pi and nearly coincident are degenerate too.
  expect_error(
      [](Omni3Settings& s) {
        s.mount_angles = {0.0, 2.0 * pi, pi};
      },
      "wheels nearly parallel or coincident");
  expect_error(
      [](Omni3Settings& s) {
        s.mount_angles = {0.0, 1e-4, pi};
      },
      "wheels nearly parallel or coincident");
  EXPECT_NO_THROW(Omni3Settings{}.validate());
}

TEST(MaxPlanarSpeed, IsTheLargestSpeedOverTheWheelBoxAtAnyHeading) {
  const Omni3 omni;
  const double vertex_max = max_planar_speed(omni);
  // A grid over the box never beats the vertices and reaches them at its corners.
  InputMatrix g;
  omni.input_matrix(State::Zero(), g);
  const Input lower = omni.input_lower();
  const Input upper = omni.input_upper();
  double grid_max = 0.0;
  constexpr int kSteps = 10;
  for (int a = 0; a <= kSteps; ++a) {
    for (int b = 0; b <= kSteps; ++b) {
      for (int c = 0; c <= kSteps; ++c) {
        Input u(3);
        const int idx[3] = {a, b, c};
        for (int i = 0; i < 3; ++i) u(i) = lower(i) + (upper(i) - lower(i)) * idx[i] / kSteps;
        grid_max = std::max(grid_max, (g.topRows<2>() * u).norm());
      }
    }
  }
  EXPECT_LE(grid_max, vertex_max + kTol);
  EXPECT_NEAR(grid_max, vertex_max, kTol);
  // 30 rad/s on 5 cm wheels moves the base faster than one wheel's rim speed (1.5 m/s).
  EXPECT_GT(vertex_max, 1.5);
  EXPECT_NEAR(max_planar_speed(omni, State(1.0, -2.0, 0.7)), vertex_max, 1e-9);
}

}  // namespace
}  // namespace cbfstl::model

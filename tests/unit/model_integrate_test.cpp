// RobotModel::integrate: the exact zero-order-hold flows of Omni3 and SingleIntegrator against
// closed forms worked out by hand and against a fine RK4 written here, independently of the
// library's default integrator.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/single_integrator.hpp"

namespace cbfstl::model {
namespace {

constexpr double kPi = std::numbers::pi;

// Classical RK4 on f(x) + g(x) u with many substeps: error ~ (dt/n)^4, far below 1e-12 here.
State fine_rk4(const RobotModel& model, const State& x, const Input& u, double dt,
               int substeps = 4000) {
  State y = x;
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    const State k1 = model.state_derivative(y, u);
    const State k2 = model.state_derivative(y + 0.5 * h * k1, u);
    const State k3 = model.state_derivative(y + 0.5 * h * k2, u);
    const State k4 = model.state_derivative(y + h * k3, u);
    y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y;
}

Input wheels_for(const Omni3& omni, double vx, double vy, double omega) {
  return omni.inverse(Twist(vx, vy, omega));
}

void expect_state_near(const State& actual, const State& expected, double tol) {
  EXPECT_NEAR(actual(0), expected(0), tol);
  EXPECT_NEAR(actual(1), expected(1), tol);
  EXPECT_NEAR(actual(2), expected(2), tol);
}

TEST(Omni3Integrate, PureTranslationMovesAlongTheRotatedBodyVelocity) {
  const Omni3 omni;
  const State x(1.0, -2.0, kPi / 2.0);
  // Body +x at heading pi/2 is world +y; body +y is world -x.
  const State next = omni.integrate(x, wheels_for(omni, 0.8, 0.3, 0.0), 2.0);
  expect_state_near(next, State(1.0 - 0.6, -2.0 + 1.6, kPi / 2.0), 1e-12);
}

TEST(Omni3Integrate, PureRotationSpinsInPlace) {
  const Omni3 omni;
  const State x(0.5, 0.25, 0.1);
  const State next = omni.integrate(x, wheels_for(omni, 0.0, 0.0, 1.5), 0.4);
  expect_state_near(next, State(0.5, 0.25, 0.1 + 0.6), 1e-12);
}

TEST(Omni3Integrate, FullCircleReturnsToTheStart) {
  const Omni3 omni;
  const State x(2.0, 3.0, 0.7);
  // v = 0.5 m/s forward, omega = 0.5 rad/s: a circle of radius 1 m in 4 pi s.
  const State next = omni.integrate(x, wheels_for(omni, 0.5, 0.0, 0.5), 4.0 * kPi);
  expect_state_near(next, State(2.0, 3.0, 0.7 + 2.0 * kPi), 1e-12);
}

TEST(Omni3Integrate, HalfCircleEndsOnTheOppositeSide) {
  const Omni3 omni;
  // Forward at 1 m/s turning left at 0.5 rad/s from the origin facing +x: a circle of radius
  // 2 m centred at (0, 2); after pi / 0.5 s the robot is at (0, 4) facing -x.
  const State next = omni.integrate(State::Zero(), wheels_for(omni, 1.0, 0.0, 0.5), 2.0 * kPi);
  expect_state_near(next, State(0.0, 4.0, kPi), 1e-12);
  // A quarter circle: at (2, 2) facing +y.
  const State quarter = omni.integrate(State::Zero(), wheels_for(omni, 1.0, 0.0, 0.5), kPi);
  expect_state_near(quarter, State(2.0, 2.0, kPi / 2.0), 1e-12);
}

TEST(Omni3Integrate, SidewaysArcTurnsRight) {
  const Omni3 omni;
  // Body +y at 1 m/s with omega = -1: the centre of the circle is at (1, 0) (the velocity
  // rotated by -90 deg over omega); after pi s the robot is at (2, 0).
  const State next = omni.integrate(State::Zero(), wheels_for(omni, 0.0, 1.0, -1.0), kPi);
  expect_state_near(next, State(2.0, 0.0, -kPi), 1e-12);
}

TEST(Omni3Integrate, ZeroStepReturnsTheState) {
  const Omni3 omni;
  const State x(0.3, -0.4, 2.0);
  const State next = omni.integrate(x, wheels_for(omni, 1.0, -1.0, 2.0), 0.0);
  EXPECT_EQ(next, x);
}

TEST(Omni3Integrate, MatchesFineRk4AtRandomStatesAndInputs) {
  const Omni3 omni;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> wheel(-30.0, 30.0);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> log_dt(-3.0, 0.0);
  for (int trial = 0; trial < 50; ++trial) {
    const State x(coordinate(rng), coordinate(rng), heading(rng));
    Input u(3);
    u << wheel(rng), wheel(rng), wheel(rng);
    const double dt = std::pow(10.0, log_dt(rng));
    expect_state_near(omni.integrate(x, u, dt), fine_rk4(omni, x, u, dt), 1e-10);
  }
}

TEST(Omni3Integrate, SeriesAndClosedFormAgreeAcrossTheSwitch) {
  const Omni3 omni;
  const State x(1.0, 2.0, -0.5);
  // omega dt on either side of the series threshold (1e-2) and deep inside it.
  for (double phi : {1e-12, 1e-6, 1e-3, 0.999e-2, 1.001e-2, 0.1}) {
    const double dt = 0.05;
    const Input u = wheels_for(omni, 1.2, -0.7, phi / dt);
    const State exact = omni.integrate(x, u, dt);
    expect_state_near(exact, fine_rk4(omni, x, u, dt, 200), 1e-13);
  }
}

TEST(Omni3Integrate, FlowComposes) {
  const Omni3 omni;
  const State x(0.0, 1.0, 0.3);
  const Input u = wheels_for(omni, 0.9, 0.2, -1.3);
  const State two_steps = omni.integrate(omni.integrate(x, u, 0.3), u, 0.5);
  expect_state_near(two_steps, omni.integrate(x, u, 0.8), 1e-14);
}

TEST(Omni3Integrate, DefaultRk4OfTheBaseClassIsCloseToTheExactFlow) {
  const Omni3 omni;
  const State x(0.0, 0.0, 1.0);
  const Input u = wheels_for(omni, 1.0, 0.5, 2.0);
  const State rk4 = omni.RobotModel::integrate(x, u, 0.02);
  expect_state_near(rk4, omni.integrate(x, u, 0.02), 1e-13);
}

TEST(SingleIntegratorIntegrate, ConstantWorldVelocity) {
  const SingleIntegrator si;
  Input u(3);
  u << 0.5, -1.0, 0.25;
  const State next = si.integrate(State(1.0, 1.0, 3.0), u, 4.0);
  expect_state_near(next, State(3.0, -3.0, 4.0), 1e-15);
  expect_state_near(next, fine_rk4(si, State(1.0, 1.0, 3.0), u, 4.0), 1e-12);
}

}  // namespace
}  // namespace cbfstl::model

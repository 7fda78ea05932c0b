#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>

#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/single_integrator.hpp"

namespace cbfstl::model {
namespace {

using std::numbers::pi;

constexpr int kSamples = 1000;

// Default layout and a deliberately asymmetric one (the closed form does not hold there, so
// the round trips exercise the numerical inverse).
std::vector<Omni3> layouts() {
  Omni3Settings skewed;
  skewed.mount_angles = {0.2, 2.0, 4.4};
  skewed.wheel_radius = 0.04;
  skewed.wheel_distance = 0.25;
  return {Omni3{}, Omni3{skewed}};
}

TEST(Omni3Kinematics, ForwardInverseRoundTrips) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> speed(-1.5, 1.5);
  std::uniform_real_distribution<double> wheel(-30.0, 30.0);
  for (const Omni3& omni : layouts()) {
    for (int k = 0; k < kSamples; ++k) {
      const Twist twist(speed(rng), speed(rng), 2.0 * speed(rng));
      const Twist back = omni.forward(omni.inverse(twist));
      EXPECT_LE((back - twist).cwiseAbs().maxCoeff(), 1e-12) << twist.transpose();
      const Eigen::Vector3d w(wheel(rng), wheel(rng), wheel(rng));
      // Wheel speeds are ~30 rad/s, so 1e-12 relative.
      EXPECT_LE((omni.inverse(omni.forward(w)) - w).cwiseAbs().maxCoeff(), 30e-12) << w.transpose();
    }
  }
}

TEST(Omni3Kinematics, InputMatrixIsRotatedForwardMap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> wheel(-30.0, 30.0);
  for (const Omni3& omni : layouts()) {
    for (int k = 0; k < kSamples; ++k) {
      const State x(3.0 * angle(rng), 3.0 * angle(rng), 4.0 * angle(rng));
      InputMatrix g;
      omni.input_matrix(x, g);
      // g g^T > 0 (LD's assumption): J is invertible and R orthogonal, so the smallest
      // eigenvalue equals the smallest of J J^T, independent of the heading.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(g * g.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(omni.forward_matrix() *
                                                               omni.forward_matrix().transpose());
      EXPECT_GT(eig.eigenvalues()(0), 0.0);
      EXPECT_NEAR(eig.eigenvalues()(0), ref.eigenvalues()(0), 1e-12);

      const Input u = Eigen::Vector3d(wheel(rng), wheel(rng), wheel(rng));
      const Twist v = omni.forward(u);
      const double c = std::cos(x(2));
      const double s = std::sin(x(2));
      const State expected(c * v(0) - s * v(1), s * v(0) + c * v(1), v(2));
      EXPECT_LE((g * u - expected).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LE((omni.body_twist(x, u) - v).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(SingleIntegratorKinematics, BodyTwistIsWorldVelocityInBodyFrame) {
  const SingleIntegrator model;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < kSamples; ++k) {
    const State x(unit(rng), unit(rng), pi * unit(rng));
    Input u(3);
    u << unit(rng), unit(rng), unit(rng);
    const Twist v = model.body_twist(x, u);
    // Rotating the body twist back by theta recovers the world velocity.
    const double c = std::cos(x(2));
    const double s = std::sin(x(2));
    EXPECT_NEAR(c * v(0) - s * v(1), u(0), 1e-14);
    EXPECT_NEAR(s * v(0) + c * v(1), u(1), 1e-14);
    EXPECT_EQ(v(2), u(2));
    EXPECT_TRUE(model.state_derivative(x, u).isApprox(State(u), 1e-15));
  }
}

}  // namespace
}  // namespace cbfstl::model

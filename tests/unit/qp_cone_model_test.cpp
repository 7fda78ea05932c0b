// The cone's model with the active set held (qp/cone_model.hpp): its root against a
// bisection on the exact residual ||(I + 2 mu' M0)^{-1} r_0|| on seeded random models, with
// repeated and zero eigenvalues, a root at mu' = 0 and a model without slope.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "qp/cone_model.hpp"

namespace cbfstl::qp::internal {
namespace {

// The model at multiplier 0: M0 = C G0 C^T and r_0 = r(0). At mu the solver sees
// M = M0 (I + 2 mu M0)^{-1} and r(mu) = (I + 2 mu M0)^{-1} r_0 (both from the reduced
// inverse Hessian of H + 2 mu C^T C, by Woodbury).
struct Truth {
  Eigen::MatrixXd M0;
  Eigen::VectorXd r_0;

  [[nodiscard]] double norm_at(double mu) const {
    const auto r = static_cast<int>(r_0.size());
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(r, r) + 2.0 * mu * M0;
    return A.llt().solve(r_0).norm();
  }

  [[nodiscard]] ConeModel model_at(double mu) const {
    const auto r = static_cast<int>(r_0.size());
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(r, r) + 2.0 * mu * M0;
    const Eigen::MatrixXd M = M0 * A.inverse();
    const Eigen::VectorXd r_mu = A.llt().solve(r_0);
    ConeModel model;
    model.rows = r;
    for (int i = 0; i < r; ++i) {
      model.r0[static_cast<std::size_t>(i)] = r_mu[i];
      for (int j = 0; j < r; ++j) {
        // Symmetrised: the solver's M is symmetric by construction.
        model.gram[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
            0.5 * (M(i, j) + M(j, i));
      }
    }
    return model;
  }

  // The root by bisection on the exact (decreasing) norm.
  [[nodiscard]] double root(double d) const {
    if (norm_at(0.0) <= d) {
      return 0.0;
    }
    double lo = 0.0;
    double hi = 1.0;
    while (norm_at(hi) > d) {
      hi *= 2.0;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (norm_at(mid) > d ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

Truth random_truth(std::mt19937& rng, int rows) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Truth t;
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(rows, rows, [&] { return normal(rng); });
  t.M0 = B * B.transpose();
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0:  // repeated eigenvalues: a multiple of the identity
      t.M0 = std::abs(normal(rng)) * Eigen::MatrixXd::Identity(rows, rows);
      break;
    case 1:  // eigenvalues spanning decades (psi bends strongly)
      t.M0 += 1e3 * B.col(0) * B.col(0).transpose();
      break;
    default:
      break;
  }
  t.r_0 = Eigen::VectorXd::NullaryExpr(rows, [&] { return normal(rng); });
  return t;
}

TEST(QpConeModel, RootMatchesTheExactResidual) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> rows(1, kMaxConeSize);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int positive = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Truth truth = random_truth(rng, rows(rng));
    const double d = truth.r_0.norm() * (0.05 + 1.2 * unit(rng));  // some roots at 0
    const double expected = truth.root(d);
    // The model is taken at a multiplier below or above the root.
    const double mu = expected > 0.0 ? expected * 3.0 * unit(rng) : 5.0 * unit(rng);
    const double got = truth.model_at(mu).root(mu, d);
    ASSERT_TRUE(std::isfinite(got)) << "trial " << trial;
    if (expected == 0.0) {
      EXPECT_EQ(got, 0.0) << "trial " << trial;
      continue;
    }
    ++positive;
    // The model at mu knows M0's large eigenvalues only to eps times the condition number
    // 1 + 2 mu lambda_max(M0) of I + 2 mu M0 (as the solver's model knows them from its
    // factor at mu): the root is as accurate as that.
    const double condition = 1.0 + 2.0 * mu * truth.M0.eigenvalues().real().maxCoeff();
    // (Measured: the residual within 2e-15 and the root within 5e-13 of the condition;
    // the root is the less certain where the residual is flat in mu.)
    EXPECT_NEAR(truth.norm_at(got), d, 1e-13 * condition * d) << "trial " << trial;
    EXPECT_NEAR(got, expected, 1e-11 * condition * expected) << "trial " << trial << ", mu " << mu;
  }
  EXPECT_GT(positive, 2000);
}

TEST(QpConeModel, ZeroEigenvalueLeavesAConstantPart) {
  // M0 = diag(1, 0): the second component of r never moves. Reachable when d exceeds it.
  Truth truth;
  truth.M0 = Eigen::Vector2d(1.0, 0.0).asDiagonal();
  truth.r_0 = Eigen::Vector2d(3.0, 1.0);
  const double d = 2.0;
  const double got = truth.model_at(0.5).root(0.5, d);
  EXPECT_NEAR(truth.norm_at(got), d, 1e-13);
  // Unreachable: d below the fixed part. Never a finite point claimed to be a root.
  const double unreachable = truth.model_at(0.5).root(0.5, 0.5);
  EXPECT_TRUE(std::isnan(unreachable) || truth.norm_at(unreachable) > 0.5);
}

TEST(QpConeModel, NoSlopeGivesNaN) {
  ConeModel model;
  model.rows = 2;
  model.r0 = {1.0, 2.0, 0.0};  // M = 0: u does not move along C
  EXPECT_TRUE(std::isnan(model.root(1.0, 1.0)));
}

TEST(QpConeModel, RootAtZeroWhenTheResidualAtZeroIsWithinD) {
  Truth truth;
  truth.M0 = Eigen::Matrix2d::Identity();
  truth.r_0 = Eigen::Vector2d(0.6, 0.0);
  EXPECT_EQ(truth.model_at(2.0).root(2.0, 1.0), 0.0);  // ||r(0)|| = 0.6 <= 1
}

}  // namespace
}  // namespace cbfstl::qp::internal

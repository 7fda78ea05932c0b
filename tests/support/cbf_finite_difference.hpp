#pragma once
/// \file
/// Central differences for checking the analytic derivatives of barrier terms.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::test {

/// Step of the central differences: truncation error ~ step^2 |f'''|, rounding ~ eps |f| / step,
/// both near 1e-10 for the barriers tested away from their kinks.
inline constexpr double kDifferenceStep = 1e-6;
/// Relative tolerance (absolute below magnitude 1) of an analytic vs a numeric derivative.
inline constexpr double kDerivativeTolerance = 1e-6;

/// d f / d x of a scalar function of the state, by central differences.
template <class F>
Eigen::RowVector3d central_gradient(F&& f, const model::State& x) {
  Eigen::RowVector3d g;
  for (int i = 0; i < 3; ++i) {
    model::State plus = x;
    model::State minus = x;
    plus(i) += kDifferenceStep;
    minus(i) -= kDifferenceStep;
    g(i) = (f(plus) - f(minus)) / (2.0 * kDifferenceStep);
  }
  return g;
}

/// d f / d t of a scalar function of time, by central differences.
template <class F>
double central_derivative(F&& f, double t) {
  return (f(t + kDifferenceStep) - f(t - kDifferenceStep)) / (2.0 * kDifferenceStep);
}

/// Passes iff |analytic - numeric| <= kDerivativeTolerance * max(1, |analytic|).
inline ::testing::AssertionResult derivative_near(double analytic, double numeric) {
  const double error = std::abs(analytic - numeric);
  if (error <= kDerivativeTolerance * std::max(1.0, std::abs(analytic))) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "analytic " << analytic << " vs numeric " << numeric << " (error " << error << ")";
}

/// Component-wise derivative_near for row vectors.
template <class A, class B>
::testing::AssertionResult derivative_near(const Eigen::MatrixBase<A>& analytic,
                                           const Eigen::MatrixBase<B>& numeric) {
  for (Eigen::Index i = 0; i < analytic.size(); ++i) {
    auto result = derivative_near(analytic(i), numeric(i));
    if (!result) return result << " at component " << i;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace cbfstl::test

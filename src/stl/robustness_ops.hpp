#pragma once
// Robustness of the atoms (method.md section 2), shared by the offline and online monitors
// so that both compute bit-identical values.

#include <cmath>
#include <limits>

#include "cbfstl/stl/formula.hpp"

namespace cbfstl::stl::internal {

/// An undefined value (NaN from 0/0, sqrt(-1), inf - inf) never satisfies: -inf. This keeps
/// min/max order-independent, so every evaluation order gives the same answer.
inline double value_robustness(double v) noexcept {
  return std::isnan(v) ? -std::numeric_limits<double>::infinity() : v;
}

inline double comparison_robustness(Comparison c, double a, double b) noexcept {
  switch (c) {
    case Comparison::kGreater:
    case Comparison::kGreaterEqual:
      return value_robustness(a - b);
    case Comparison::kLess:
    case Comparison::kLessEqual:
      return value_robustness(b - a);
    case Comparison::kEqual:
      return value_robustness(-std::abs(a - b));
    case Comparison::kNotEqual:
      return value_robustness(std::abs(a - b));
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace cbfstl::stl::internal

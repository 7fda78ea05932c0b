#pragma once
/// \file
/// An independent check of a qp::Result against the KKT conditions of its problem, using
/// only the returned point and multipliers (not the residuals the solver reports). On
/// kInfeasible the rows are taken as relaxed by result.relaxation.

#include <string>

#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"

namespace cbfstl::qp::testing {

struct KktReport {
  double primal = 0.0;  ///< largest violation (rows relaxed) / (1 + |scaled rhs|), >= 0
  double dual = 0.0;    ///< relative stationarity residual
  /// largest min(|multiplier| / (1 + largest multiplier), |slack| / (1 + |rhs|))
  double complementarity = 0.0;
  double sign = 0.0;            ///< largest wrong-sign multiplier part, relative
  double cone_alignment = 0.0;  ///< ||w_k - lambda_k r_k / d_k||, relative

  [[nodiscard]] bool ok(double tolerance) const {
    return primal <= tolerance && dual <= tolerance && complementarity <= tolerance &&
           sign <= tolerance && cone_alignment <= tolerance;
  }
  [[nodiscard]] std::string describe() const;
};

[[nodiscard]] KktReport check_kkt(const Problem& problem, const Result& result);

}  // namespace cbfstl::qp::testing

#pragma once
/// \file
/// What a solve returns: an outcome (never an exception), the point, multipliers, the active
/// set and the residuals that certify the answer.

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "cbfstl/qp/problem.hpp"

namespace cbfstl::qp {

enum class Status {
  kSolved,          ///< KKT point found within tolerance
  kInfeasible,      ///< constraints conflict; u is the least-violation point (see Solver)
  kIterationLimit,  ///< gave up; u satisfies the box and the cones when that was reachable
  kInvalidInput,    ///< NaN/inf data, H not positive definite, bad sizes; u = 0
};

[[nodiscard]] std::string_view to_string(Status status) noexcept;

/// Which constraint an active-set entry refers to.
enum class ConstraintKind { kRow, kLower, kUpper, kCone };

struct ActiveConstraint {
  ConstraintKind kind = ConstraintKind::kRow;
  int index = 0;  ///< row index, variable index, or cone index
};

struct Result {
  /// Allocates the per-row storage for `capacity`.
  explicit Result(const Capacity& capacity);

  Status status = Status::kInvalidInput;
  Vector u;                         ///< the answer, size n
  double objective = 0.0;           ///< 1/2 u^T H u + f^T u
  int iterations = 0;               ///< active-set changes + cone Newton steps
  Eigen::VectorXd row_multipliers;  ///< >= 0, size max_rows (first num_rows used)
  Vector bound_multipliers;         ///< > 0 lower bound active, < 0 upper bound active
  /// >= 0: multiplier of ||C_k u + c_k|| <= d_k in its norm form; equals ||cone_duals[k]||.
  std::array<double, kMaxCones> cone_multipliers{};
  /// w_k, the cone's dual vector (size of c_k): stationarity reads
  /// H u + f - A^T row_multipliers - bound_multipliers + sum_k C_k^T w_k = 0, with
  /// w_k = cone_multipliers[k] (C_k u + c_k) / d_k when d_k > 0 (free when d_k = 0).
  std::array<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConeSize, 1>, kMaxCones> cone_duals;
  std::array<ActiveConstraint, kMaxVariables + kMaxCones> active{};
  int num_active = 0;
  /// Largest constraint violation at u, scaled per constraint (rows by ||a_i||, zero rows
  /// a_i = 0 unscaled, cones as ||C u + c|| - d) [same units as u]; <= tolerance on kSolved.
  /// On kInfeasible: the least achievable violation.
  double primal_residual = 0.0;
  /// t >= 0: on kInfeasible the multipliers, dual_residual and complementarity refer to the
  /// relaxed rows a_i u >= b_i - t ||a_i|| (t = least scaled violation); 0 otherwise.
  double relaxation = 0.0;
  /// ||H u + f - A^T lambda - z + sum C^T w||_inf / (1 + largest |term| of that sum).
  /// NaN when SolverSettings::certificate is false, as is complementarity.
  double dual_residual = 0.0;
  /// Complementarity as the NCP function: max over constraints with a multiplier of
  /// min(|multiplier| / max(1, largest |multiplier|), |slack| / (1 + |rhs|)), rows scaled
  /// by ||a_i||. One of the two must vanish; this stays meaningful when a cone barely
  /// touches the rest and the multipliers become large.
  double complementarity = 0.0;
};

}  // namespace cbfstl::qp

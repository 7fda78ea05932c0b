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
  kIterationLimit,  ///< gave up; u is the last iterate, feasible for the box and the cones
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
  std::array<double, kMaxCones> cone_multipliers{};  ///< >= 0
  std::array<ActiveConstraint, kMaxVariables + kMaxCones> active{};
  int num_active = 0;
  /// Largest constraint violation at u, scaled per constraint (rows by ||a_i||) [same units
  /// as u]; <= 1e-9 on kSolved. On kInfeasible: the least achievable violation.
  double primal_residual = 0.0;
  /// ||H u + f - A^T lambda - bound terms + cone terms||_inf relative to problem scale.
  double dual_residual = 0.0;
  /// max |multiplier * slack| over all constraints, relative to problem scale.
  double complementarity = 0.0;
};

}  // namespace cbfstl::qp

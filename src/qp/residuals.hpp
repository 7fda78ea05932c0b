#pragma once
/// \file
/// The numbers a Result reports about its point: the objective and the certificate
/// (primal_residual, dual_residual, complementarity), computed from the problem data and
/// the returned point and multipliers alone.

#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"

namespace cbfstl::qp::internal {

/// Largest scaled violation of the non-zero rows alone (may be negative: all strictly hold).
[[nodiscard]] double max_row_violation(const Problem& problem, const Vector& u) noexcept;

/// What the caller already knows about the problem and result.u, so that it need not be
/// computed again.
struct KnownAtAnswer {
  /// The rows' part of primal_residual at result.u (ConstraintSet::scanned_row_violation);
  /// the rows are then visited only where result.active lists them, so it must list every
  /// row with a multiplier, and `inv_norm` is read only there.
  const double* row_violation = nullptr;
  /// problem.H is diagonal (its off-diagonal entries are exactly 0): H u skips the zeros.
  bool diagonal_h = false;
};

/// Fills result.objective, primal_residual, dual_residual and complementarity of a result as the
/// solver fills it (a multiplier on at most n rows); the rows are taken as relaxed by
/// result.relaxation for the dual quantities. `inv_norm` holds 1/||a_i|| (0 for zero rows).
/// `certificate` false: primal_residual only; dual_residual and complementarity become NaN.
void compute_objective_and_residuals(const Problem& problem, Result& result,
                                     const Eigen::VectorXd& inv_norm, const KnownAtAnswer& known,
                                     bool certificate) noexcept;

}  // namespace cbfstl::qp::internal

#pragma once
/// \file
/// The certificate numbers of a Result (primal_residual, dual_residual, complementarity),
/// computed from the problem data and the returned point and multipliers alone.

#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"

namespace cbfstl::qp::internal {

/// Largest scaled violation at u: rows by ||a_i|| (zero rows unscaled), bounds, cones as
/// ||C u + c|| - d; >= 0. With `rows` false the rows are left out.
/// `inv_norm` (optional) holds 1/||a_i|| (0 for zero rows), saving the row norms.
[[nodiscard]] double max_violation(const Problem& problem, const Vector& u, bool rows,
                                   const Eigen::VectorXd* inv_norm = nullptr) noexcept;

/// Largest scaled violation of the non-zero rows alone (may be negative: all strictly hold).
[[nodiscard]] double max_row_violation(const Problem& problem, const Vector& u) noexcept;

/// Fills result.primal_residual, dual_residual and complementarity; the rows are taken as
/// relaxed by result.relaxation for the dual quantities.
void compute_residuals(const Problem& problem, Result& result,
                       const Eigen::VectorXd* inv_norm = nullptr) noexcept;

}  // namespace cbfstl::qp::internal

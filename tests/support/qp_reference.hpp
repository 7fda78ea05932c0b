#pragma once
/// \file
/// An independent, slow, exact solver for small qp::Problems (n <= 5, rows <= 8, at most one
/// cone), used to check qp::Solver. It enumerates linearly independent sets of active rows
/// and bounds, smallest first; for each set it solves the equality-constrained problem
/// with the cone inactive (Schur complement) and with the cone active (closed form in the
/// null space after simultaneous diagonalisation of the reduced H and C^T C, then bisection
/// on the cone multiplier, along which ||C u + c|| is monotone), and accepts the best
/// objective among the sets whose point satisfies the KKT conditions. A cone with d = 0 is
/// the equality C u + c = 0. No candidate at all means infeasible.

#include <Eigen/Core>

#include "cbfstl/qp/problem.hpp"

namespace cbfstl::qp::testing {

struct ReferenceSolution {
  bool feasible = false;
  Eigen::VectorXd u;
  double objective = 0.0;
};

[[nodiscard]] ReferenceSolution reference_solve(const Problem& problem);

/// A copy of `problem` with every non-zero row relaxed to a_i u >= b_i - t ||a_i||.
[[nodiscard]] Problem relaxed(const Problem& problem, double t);

}  // namespace cbfstl::qp::testing

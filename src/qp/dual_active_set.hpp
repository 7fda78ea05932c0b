#pragma once
/// \file
/// Goldfarb-Idnani dual active-set method for min 1/2 u^T H u + f^T u s.t. the constraints
/// of a ConstraintSet, with H symmetric positive definite. It keeps J = L^{-T} Q (H = L L^T)
/// and the upper-triangular R with J^T N = [R; 0] for the active normals N, so that
/// J2 J2^T (J2 = trailing n - q columns of J) is the reduced inverse Hessian on the null
/// space of the active normals. Fixed-size storage: solving never allocates.

#include <array>
#include <vector>

#include "cbfstl/qp/problem.hpp"
#include "qp/constraint_set.hpp"

namespace cbfstl::qp::internal {

enum class GiOutcome { kOptimal, kInfeasible, kIterationLimit };

class DualActiveSet {
 public:
  explicit DualActiveSet(int max_constraints);

  /// Factors H (n x n, symmetric) and keeps f; false when a Cholesky pivot is not above
  /// min_pivot_ratio times the largest diagonal entry (not positive definite).
  bool factor(const Matrix& H, const Vector& f, double min_pivot_ratio) noexcept;

  /// Runs the method from the unconstrained minimiser of the factored problem, first trying
  /// the constraints in warm[0..num_warm) (in order) when violated. `iterations` counts
  /// active-set changes (adding a warm constraint by a full step is free) and is checked
  /// against `iteration_limit` (both cumulative over the caller's solve).
  GiOutcome solve(ConstraintSet& set, const int* warm, int num_warm, int iteration_limit,
                  int& iterations) noexcept;

  [[nodiscard]] const Vector& u() const noexcept { return u_; }
  [[nodiscard]] int num_active() const noexcept { return q_; }
  [[nodiscard]] int active(int j) const noexcept { return active_[static_cast<std::size_t>(j)]; }
  [[nodiscard]] double multiplier(int j) const noexcept {
    return lambda_[static_cast<std::size_t>(j)];
  }
  /// ||J2^T g||^2 and (J2^T g)^T (J2^T h): g^T G h with G the reduced inverse Hessian.
  [[nodiscard]] double reduced_product(const Vector& g, const Vector& h) const noexcept;

 private:
  void add_constraint() noexcept;
  void drop_constraint(int k) noexcept;

  int n_ = 0;
  int q_ = 0;
  Matrix L_;
  Matrix J0_;  // L^{-T} as factored
  Matrix J_;
  Matrix R_;
  Vector u_;
  Vector f_;
  Vector np_;  // normal of the constraint being added
  Vector d_;   // J^T np
  Vector z_;   // primal step direction
  Vector r_;   // dual step direction
  std::array<int, kMaxVariables> active_{};
  std::array<double, kMaxVariables> lambda_{};
  std::vector<char> is_active_;
};

}  // namespace cbfstl::qp::internal

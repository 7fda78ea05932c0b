#pragma once
/// \file
/// The linear constraints the dual active-set method sees, all as n^T u >= rhs with unit
/// normals: the problem's rows scaled by 1/||a_i|| (optionally relaxed by a shift t and
/// optionally switched off), the finite box bounds, and the rows of every cone with d = 0
/// (C u + c = 0, equalities). Indices: rows [0, m), lower bounds [m, m + n), upper bounds
/// [m + n, m + 2n), cone equalities [m + 2n, m + 2n + num_equalities).

#include <array>
#include <limits>
#include <vector>

#include "cbfstl/qp/problem.hpp"
#include "qp/borrowed.hpp"

namespace cbfstl::qp::internal {

inline constexpr int kMaxEqualities = kMaxCones * kMaxConeSize;

class ConstraintSet {
 public:
  explicit ConstraintSet(const Capacity& capacity);

  /// Takes the rows and collects the cone equalities of `problem` (validated except for the
  /// finiteness of A and b). Returns false when a cone equality reads 0 = c_j != 0 (the hard
  /// constraints are empty). A row's scale 1/||a_i|| is computed when first needed: at an
  /// answer most rows hold with room to spare and never need it.
  bool prepare(const Problem& problem, double tolerance) noexcept;
  /// Whether every row has been looked at since prepare(): by a most_violated() scan of the
  /// enabled rows, or by check_rows(). Until then finite_rows() and zero_row_violation()
  /// cover only the rows seen.
  [[nodiscard]] bool rows_checked() const noexcept { return rows_checked_; }
  /// Looks at every row.
  void check_rows() noexcept;
  /// False when some row of A, or its b, holds a NaN or an infinity. A row found so is never
  /// violated, never active: the caller reports invalid input.
  [[nodiscard]] bool finite_rows() const noexcept { return finite_rows_; }
  /// max(0, largest b_i of a zero row a_i = 0): the violation no u can reduce.
  [[nodiscard]] double zero_row_violation() const noexcept { return zero_row_violation_; }
  /// 1/||a_i|| of every row (0 for a zero row), all computed.
  [[nodiscard]] const Eigen::VectorXd& inv_norms() noexcept;
  /// The same as far as computed so far (inv_norm(i) was called): -1 for the other rows.
  [[nodiscard]] const Eigen::VectorXd& known_inv_norms() const noexcept { return inv_norm_; }

  /// Relaxes every row to a~_i u >= b~_i - shift (scaled units).
  void set_shift(double shift) noexcept { shift_ = shift; }
  /// Switching the rows off leaves the box and the cone equalities.
  void set_rows_enabled(bool enabled) noexcept { rows_enabled_ = enabled; }

  [[nodiscard]] int size() const noexcept { return m_ + 2 * n_ + num_equalities_; }
  [[nodiscard]] int num_rows() const noexcept { return m_; }
  [[nodiscard]] int num_variables() const noexcept { return n_; }
  [[nodiscard]] bool is_equality(int p) const noexcept { return p >= m_ + 2 * n_; }
  /// A box bound: lower [m, m + n) or upper [m + n, m + 2n).
  [[nodiscard]] bool is_bound(int p) const noexcept { return p >= m_ && p < m_ + 2 * n_; }
  /// The value of box bound p (lower or upper; may be infinite).
  [[nodiscard]] double bound_value(int p) const noexcept {
    return p < m_ + n_ ? problem_->lower[p - m_] : problem_->upper[p - m_ - n_];
  }
  [[nodiscard]] bool is_zero_row(int i) const noexcept { return inv_norm(i) == 0.0; }
  /// 1/||a_i||, 0 for a zero row (and for a row that is not finite).
  [[nodiscard]] double inv_norm(int i) const noexcept {
    if (inv_norm_[i] < 0.0) {
      compute_norm(i);
    }
    return inv_norm_[i];
  }
  /// For equality p: the cone it comes from, the row of C, the sign and 1/||C_j||.
  [[nodiscard]] int equality_cone(int p) const noexcept { return eq_cone_[eq(p)]; }
  [[nodiscard]] int equality_row(int p) const noexcept { return eq_row_[eq(p)]; }
  [[nodiscard]] double equality_scale(int p) const noexcept {
    return eq_sign_[eq(p)] * eq_inv_norm_[eq(p)];
  }

  /// out[0..n) = unit normal of constraint p.
  void normal(int p, double* out) const noexcept;
  /// n_p^T u - rhs_p (+infinity for an infinite bound or a switched-off row).
  [[nodiscard]] double slack(int p, const Vector& u) const noexcept;
  /// rhs_p, the same as slack's (-infinity for an infinite bound, a zero or switched-off row:
  /// no u can make those active). Inline: the box prefix's start reads it for each bound.
  [[nodiscard]] double rhs(int p) const noexcept {
    if (p < m_) {
      return rows_enabled_ && !is_zero_row(p) ? problem_->b[p] * inv_norm(p) - shift_
                                              : -std::numeric_limits<double>::infinity();
    }
    if (p < m_ + 2 * n_) {
      return p < m_ + n_ ? bound_value(p) : -bound_value(p);
    }
    return eq_sign_[eq(p)] * eq_rhs_[eq(p)];
  }
  /// Slack below -tolerance(p) counts as violated.
  [[nodiscard]] double tolerance(int p) const noexcept;
  /// Turns equality p so that its current slack is <= 0 (equalities are handled as the
  /// inequality they violate).
  void orient_equality(int p, const Vector& u) noexcept;
  /// The most violated constraint with active[p] == 0, or -1 when all hold; `slack` gets
  /// its slack(p, u), bit for bit (after orient_equality for an equality).
  [[nodiscard]] int most_violated(const Vector& u, const std::vector<char>& active,
                                  double& slack) noexcept;

  /// Whether the last most_violated() scan of the enabled rows (since prepare) was at
  /// exactly this u. The solver's final scan is at its answer, so the answer's row
  /// violation need not be computed again.
  [[nodiscard]] bool scanned_at(const Vector& u) const noexcept;
  /// At the u of that scan: the largest violation of all rows, each in its residual units
  /// (non-zero rows scaled by 1/||a_i|| and unrelaxed, zero rows b_i), or 0 when all hold.
  [[nodiscard]] double scanned_row_violation() const noexcept;

 private:
  [[nodiscard]] int eq(int p) const noexcept { return p - m_ - 2 * n_; }
  [[nodiscard]] double row_dot(int i, const Vector& u) const noexcept;  // a_i^T u, unscaled
  void compute_norm(int i) const noexcept;

  Borrowed<Problem> problem_;  // the problem of this solve, read in place
  int n_ = 0;
  int m_ = 0;
  double tolerance_ = 0.0;
  double shift_ = 0.0;
  bool rows_enabled_ = true;
  // Filled as rows are first needed, so also by const readers (caches).
  mutable bool finite_rows_ = true;
  bool rows_checked_ = false;
  double zero_row_violation_ = 0.0;
  bool scan_valid_ = false;  // scan_u_ and scan_violation_ are from this problem
  Vector scan_u_;
  double scan_violation_ = 0.0;
  mutable Eigen::VectorXd inv_norm_;  // 1/||a_i|| (0 for a zero row), or -1 until needed
  int num_equalities_ = 0;
  std::array<std::array<double, kMaxVariables>, kMaxEqualities> eq_normal_{};
  std::array<double, kMaxEqualities> eq_rhs_{};
  std::array<double, kMaxEqualities> eq_sign_{};
  std::array<double, kMaxEqualities> eq_inv_norm_{};
  std::array<int, kMaxEqualities> eq_cone_{};
  std::array<int, kMaxEqualities> eq_row_{};
};

}  // namespace cbfstl::qp::internal

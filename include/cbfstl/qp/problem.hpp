#pragma once
/// \file
/// A small convex QP with second-order cones:
///
///     min_u  1/2 u^T H u + f^T u
///     s.t.   A u >= b                       (num_rows() linear rows)
///            lower <= u <= upper            (box; +-infinity allowed)
///            ||C_k u + c_k|| <= d_k         (num_cones() second-order cones)
///
/// Sized once at construction (Capacity); filling it in and solving never allocates.

#include <Eigen/Core>
#include <array>

namespace cbfstl::qp {

inline constexpr int kMaxVariables = 8;  ///< decision variables, slacks included
inline constexpr int kMaxConeSize = 3;   ///< rows of each cone's C
inline constexpr int kMaxCones = 2;      ///< cones per problem

using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVariables, 1>;
using Matrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVariables, kMaxVariables>;
/// Linear rows, one constraint per row; storage is allocated once at construction.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The fixed limits a Problem, a Solver and a Result are built for.
struct Capacity {
  int num_variables = 3;  ///< n, 1..kMaxVariables
  int max_rows = 16;      ///< linear rows the problem may hold, >= 0
  int max_cones = 1;      ///< cones the problem may hold, 0..kMaxCones

  /// Throws cbfstl::Error naming the field and the value.
  void validate() const;
};

/// A cone's C: at most kMaxConeSize x kMaxVariables, in fixed storage.
using ConeMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConeSize, kMaxVariables>;

/// ||C u + c|| <= d.
struct Cone {
  ConeMatrix C;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConeSize, 1> c;
  double d = 0.0;
};

class Problem {
 public:
  /// Validates `capacity` (throws cbfstl::Error) and allocates all storage; afterwards the
  /// problem holds no rows and no cones, H = I, f = 0 and an unbounded box.
  explicit Problem(const Capacity& capacity);

  [[nodiscard]] const Capacity& capacity() const noexcept { return capacity_; }
  [[nodiscard]] int num_variables() const noexcept { return capacity_.num_variables; }
  [[nodiscard]] int num_rows() const noexcept { return num_rows_; }
  [[nodiscard]] int num_cones() const noexcept { return num_cones_; }

  /// Sets how many of the leading rows of A, b are in use; clamped to [0, max_rows].
  void set_num_rows(int rows) noexcept;
  /// Sets how many of the leading cones are in use; clamped to [0, max_cones].
  void set_num_cones(int cones) noexcept;
  /// Appends row a^T u >= rhs; returns its index, or -1 when the capacity is full.
  int add_row(const Eigen::Ref<const Eigen::RowVectorXd>& a, double rhs) noexcept;
  /// Removes all rows and cones and opens the box; keeps H and f.
  void clear_constraints() noexcept;

  Matrix H;                           ///< n x n, symmetric positive definite
  Vector f;                           ///< n
  RowMatrix A;                        ///< max_rows x n; the first num_rows() rows are used
  Eigen::VectorXd b;                  ///< max_rows; the first num_rows() entries are used
  Vector lower;                       ///< n, may be -infinity
  Vector upper;                       ///< n, may be +infinity
  std::array<Cone, kMaxCones> cones;  ///< the first num_cones() are used; C is cone_size x n

 private:
  Capacity capacity_;
  int num_rows_ = 0;
  int num_cones_ = 0;
};

}  // namespace cbfstl::qp

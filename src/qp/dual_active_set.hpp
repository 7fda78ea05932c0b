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
#include "qp/borrowed.hpp"
#include "qp/box_prefix.hpp"
#include "qp/cone_model.hpp"
#include "qp/constraint_set.hpp"

namespace cbfstl::qp::internal {

enum class GiOutcome { kOptimal, kInfeasible, kIterationLimit };

class DualActiveSet {
 public:
  explicit DualActiveSet(int max_constraints);
  // It may point into itself (the factor in use): neither copied nor moved.
  DualActiveSet(const DualActiveSet&) = delete;
  DualActiveSet& operator=(const DualActiveSet&) = delete;

  /// Factors H (n x n, symmetric) and takes f; false when a Cholesky pivot is not above
  /// min_pivot_ratio times the largest diagonal entry (not positive definite). Like a loaded
  /// factor, f is read in place (each solve starts from it): it must stay unchanged until
  /// the next call that takes an f.
  bool factor(const Matrix& H, const Vector& f, double min_pivot_ratio) noexcept;
  /// The factor in use (L^{-T} after factor()), and a way to put a saved one back (so that
  /// an unchanged H is never factored twice). A loaded or set factor is used in place, not
  /// copied: it must stay unchanged until the next factor(), load_factor() or set_factor().
  [[nodiscard]] const Square& factor_matrix() const noexcept { return *j0_; }
  [[nodiscard]] int factor_size() const noexcept { return n_; }
  /// Identifies the factorisation in use: every factor() call makes a new id, and a saved
  /// factor is put back with the id it had.
  [[nodiscard]] long factor_id() const noexcept { return factor_id_; }
  /// Whether the factor in use is diagonal (factor() of a diagonal H, as a controller's cost
  /// usually is): the products with J then skip its zeros until a constraint is added.
  [[nodiscard]] bool factor_diagonal() const noexcept { return j0_diagonal_; }
  void load_factor(const Square& inverse_factor, int n, long id, bool diagonal) noexcept;
  /// Takes a factor made elsewhere (J^T H J = I for the H of the problem to solve, any J, not
  /// only L^{-T}) and f; it gets a new id.
  void set_factor(const Square& inverse_factor, int n, const Vector& f) noexcept;
  /// Replaces f, keeping the factorisation.
  void set_linear(const Vector& f) noexcept { f_ = Borrowed<Vector>(f); }

  /// Runs the method from the unconstrained minimiser of the factored problem, first trying
  /// the constraints in warm[0..num_warm) (in order) when violated. When the leading warm
  /// entries are box bounds, the factors they leave are kept, and the next solve with the same
  /// factor and the same leading bounds starts from them (BoxPrefix), so callers should list
  /// bounds first; `reuse_box_prefix` = false always starts afresh. `iterations` counts
  /// active-set changes (adding a warm constraint by a full step is free) and is checked
  /// against `iteration_limit` (both cumulative over the caller's solve).
  GiOutcome solve(ConstraintSet& set, const int* warm, int num_warm, int iteration_limit,
                  int& iterations, bool reuse_box_prefix = true) noexcept;
  /// Solves that started from a kept BoxPrefix (a measure for tests and benchmarks).
  [[nodiscard]] long box_prefix_starts() const noexcept { return box_prefix_starts_; }
  /// The steady solve of a control loop in which one cone binds, in three calls: hold the
  /// last active set, measure the cone there, move to the cone's root and verify.
  ///
  /// hold() makes warm[0..num_warm) the active set without running the method: their
  /// factors (a kept BoxPrefix for the leading box bounds where it matches, else added and
  /// kept) and the minimiser over them held as equalities, as y = J^{-1} u. False, leaving
  /// the state of no use, when one of them is an equality, an infinite bound or a zero row,
  /// or depends on the ones before it.
  [[nodiscard]] bool hold(const ConstraintSet& set, const int* warm, int num_warm,
                          bool reuse_box_prefix) noexcept;
  /// After hold(): the cone ||C u + c|| <= d's model at that minimiser (mu = 0, the factor
  /// of H): r0 = C u + c and M = (C J2)(C J2)^T (qp/cone_model.hpp).
  void held_cone_model(const ConeMatrix& C, const Vector& c, ConeModel& model) noexcept;
  /// After held_cone_model(): u and the multipliers at the optimum of the problem with the
  /// cone's squared form at multiplier mu (> 0) and the held active set, in closed form
  /// (y2 = -(J^T f)_2 - 2 mu W2^T s, R lambda = y1 + (J^T f)_1 + 2 mu W1^T s, W = C J and
  /// s = (I + 2 mu M)^{-1} r0 the residual there). Returns whether that is the optimum of
  /// the problem: every inequality multiplier >= 0 and no constraint of `set` violated (one
  /// scan). The cone's own gap at u is the caller's to check.
  [[nodiscard]] bool move_held(ConstraintSet& set, const ConeModel& model, double mu) noexcept;

  [[nodiscard]] const Vector& u() const noexcept { return u_; }
  [[nodiscard]] int num_active() const noexcept { return q_; }
  [[nodiscard]] int active(int j) const noexcept { return active_[j]; }
  [[nodiscard]] double multiplier(int j) const noexcept { return lambda_[j]; }
  /// ||J2^T g||^2 and (J2^T g)^T (J2^T h): g^T G h with G the reduced inverse Hessian.
  [[nodiscard]] double reduced_product(const Vector& g, const Vector& h) const noexcept;
  /// M = (C J2)(C J2)^T for a cone's C (rows x n): the matrix of its ConeModel.
  void reduced_gram(const ConeMatrix& C, ConeModel::Gram& M) const noexcept;
  /// With the active set held, moves u and the multipliers to the optimum of the problem
  /// whose Hessian and linear term gain 2 delta C^T C and 2 delta C^T c (a cone's multiplier
  /// moved by delta), in closed form from the residual r = C u + c at the current u and
  /// M = reduced_gram(C) (qp/cone_model.hpp): with s = (I + 2 delta M)^{-1} r, the residual
  /// at the new point, u gains -2 delta J2 J2^T C^T s and the multipliers 2 delta R^{-1}
  /// J1^T C^T s. Returns whether that is the optimum of the moved problem: every inequality
  /// multiplier >= 0 and no constraint of `set` violated (one scan). False leaves u and the
  /// multipliers of no use: the caller solves again. J stays the factor of the Hessian before
  /// the move (only the next solve's start reads it).
  [[nodiscard]] bool move_along_cone(ConstraintSet& set, const ConeMatrix& C,
                                     const ConeModel& model, double delta) noexcept;
  /// Where the held active set pins u along C (M r = 0, no slope in the model), the
  /// multipliers move linearly with the cone's multiplier, as lambda + 2 delta R^{-1} J1^T
  /// C^T r: the least delta > 0 at which an inequality multiplier reaches 0, or +infinity
  /// when none decreases.
  [[nodiscard]] double held_breakpoint(const ConstraintSet& set, const ConeMatrix& C,
                                       const ConeModel& model) const noexcept;

 private:
  template <int N>
  bool factor_n(const Matrix& H, double min_pivot_ratio) noexcept;
  template <int N>
  GiOutcome solve_n(ConstraintSet& set, const int* warm, int num_warm, int iteration_limit,
                    int& iterations, bool reuse_box_prefix) noexcept;
  template <int N>
  void add_constraint(bool bound) noexcept;
  template <int N>
  void reflect() noexcept;  // add_constraint's two ways to zero d[q+1..n)
  template <int N>
  void rotate() noexcept;
  template <int N>
  void drop_constraint(int k) noexcept;
  template <int N>
  void start_unconstrained() noexcept;
  // out = J^T x and out = J x on the n x n block in use.
  template <int N>
  void times_jt(const double* x, double* out) const noexcept;
  template <int N>
  void times_j(const double* x, double* out) const noexcept;
  template <int N>
  void reduced_gram_n(const ConeMatrix& C, ConeModel::Gram& M) const noexcept;
  template <int N>
  [[nodiscard]] bool move_along_cone_n(ConstraintSet& set, const ConeMatrix& C,
                                       const ConeModel& model, double delta) noexcept;
  /// Empties the active set (the start of every solve).
  void clear_active() noexcept;
  /// How many of the leading warm entries are box bounds (0 without reuse_box_prefix): the
  /// prefix whose factors the solve and the held solve keep between solves.
  [[nodiscard]] static int leading_bounds(const ConstraintSet& set, const int* warm, int num_warm,
                                          bool reuse_box_prefix) noexcept;
  [[nodiscard]] bool prefix_matches(const ConstraintSet& set, const int* warm,
                                    int length) const noexcept;
  void save_prefix(const ConstraintSet& set, const int* warm, int length) noexcept;
  template <int N>
  [[nodiscard]] bool restore_prefix(const ConstraintSet& set) noexcept;
  template <int N>
  [[nodiscard]] bool hold_n(const ConstraintSet& set, const int* warm, int num_warm,
                            bool reuse_box_prefix) noexcept;
  template <int N>
  void held_cone_model_n(const ConeMatrix& C, const Vector& c, ConeModel& model) noexcept;
  template <int N>
  [[nodiscard]] bool move_held_n(ConstraintSet& set, const ConeModel& model, double mu) noexcept;
  // The minimiser with active[0..q) held as equalities, for the factors J, R they leave, as
  // y = J^{-1} u, and g = J^T f; false when a right-hand side is not finite.
  template <int N>
  [[nodiscard]] bool held_minimiser(const ConstraintSet& set, const Square& J, const Square& R,
                                    const std::array<int, kMaxVariables>& active, int q,
                                    std::array<double, kMaxVariables>& y,
                                    std::array<double, kMaxVariables>& g) const noexcept;

  int n_ = 0;
  int q_ = 0;
  long factor_id_ = 0;
  long next_factor_id_ = 0;
  long box_prefix_starts_ = 0;
  Square L_ = Square::Zero();
  Square J0_ = Square::Zero();  // L^{-T} as factored
  Borrowed<Square> j0_{J0_};    // the factor in use: J0_ or the caller's
  bool j0_diagonal_ = false;    // *j0_ is diagonal
  Square J_ = Square::Zero();
  bool j_diagonal_ = false;  // J_ is still the diagonal *j0_ (no constraint added yet)
  Square R_ = Square::Zero();
  Vector u_;
  Borrowed<Vector> f_;                      // the caller's f, in place
  std::array<double, kMaxVariables> np_{};  // normal of the constraint being added
  std::array<double, kMaxVariables> d_{};   // J^T np
  std::array<double, kMaxVariables> z_{};   // primal step direction
  std::array<double, kMaxVariables> r_{};   // dual step direction
  std::array<int, kMaxVariables> active_{};
  std::array<double, kMaxVariables> lambda_{};
  std::vector<char> is_active_;
  BoxPrefix prefix_;
  // The held solve's state between its calls: y = J^{-1} u and g = J^T f at the held
  // minimiser, W = C J for the cone (row by row).
  std::array<double, kMaxVariables> held_y_{};
  std::array<double, kMaxVariables> held_g_{};
  std::array<std::array<double, kMaxVariables>, kMaxConeSize> held_w_{};
};

}  // namespace cbfstl::qp::internal

#pragma once
/// \file
/// Exact dense solver for qp::Problem: an active-set method for the linear rows and the box,
/// with each second-order cone handled exactly (no polygon): when a cone is active its
/// multiplier is found by a safeguarded Newton iteration on the KKT conditions to machine
/// precision. Warm-starts from the previous solve's active set. Allocates only in the
/// constructor.

#include <memory>

#include "cbfstl/qp/problem.hpp"
#include "cbfstl/qp/result.hpp"

namespace cbfstl::qp {

struct SolverSettings {
  /// Limit on active-set changes plus cone Newton steps per QP solve (an infeasible problem
  /// runs several QP solves, each with this limit), >= 1.
  int max_iterations = 200;
  /// Feasibility tolerance on scaled constraint violation, relative: constraint i counts as
  /// satisfied when its scaled slack is >= -tol (1 + |scaled rhs_i|); in (0, 1e-3].
  double feasibility_tolerance = 1e-10;
  /// Start from the previous solve's active set (when the problem shape is unchanged).
  bool warm_start = true;
  /// With a warm start, keep the factors of the box bounds it holds (in a control loop the
  /// slacks' lower bounds, every step) and start from their closed-form minimiser whenever H
  /// and the set of bounds are unchanged; docs/design/qp-solver.md. false: always add them
  /// one by one. Both give the optimum; they differ in rounding.
  bool reuse_box_prefix = true;
  /// Compute the dual half of the answer's certificate, Result::dual_residual and
  /// complementarity (stationarity from the multipliers). false: they are NaN, and only
  /// primal_residual is filled, which the method's last scan of the rows yields almost free;
  /// the answer itself is the same. For loops that never read them (control::Controller).
  bool certificate = true;
  /// When the rows conflict, find the least-violation point (a bisection of QP solves, tens
  /// of microseconds). false: answer Status::kInfeasible as soon as the conflict is proved,
  /// with u a point of the box (for callers that handle a conflict themselves, as the
  /// controller's prioritised fallback does).
  bool least_violation = true;

  /// Throws cbfstl::Error naming the field and the value.
  void validate() const;
};

class Solver {
 public:
  /// Validates both arguments (throws cbfstl::Error) and allocates the workspace.
  explicit Solver(const Capacity& capacity, const SolverSettings& settings = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Solves `problem` (whose capacity must not exceed this solver's) into `result` (built for
  /// at least problem.num_rows() rows). Never throws, never allocates. Infeasible constraints
  /// give Status::kInfeasible with result.u the least-violation point: the u within the box
  /// and the cones that minimises the largest scaled row violation max_i (b_i - a_i u) /
  /// ||a_i|| over the non-zero rows, ties broken by the objective (a zero row a_i = 0 is
  /// satisfied iff b_i <= 0 and cannot be influenced). When the box and the cones alone
  /// are empty, u is the box-clamped last iterate and primal_residual its violation. With
  /// SolverSettings::least_violation off, conflicting rows give kInfeasible at once, u in the
  /// box.
  Status solve(const Problem& problem, Result& result) noexcept;

  /// Forgets the warm start.
  void reset() noexcept;

  /// Solves so far that started from kept box-bound factors (SolverSettings::
  /// reuse_box_prefix); for tests and benchmarks.
  [[nodiscard]] long box_prefix_starts() const noexcept;
  /// Solves so far answered by holding the last active set with one binding cone (the
  /// steady solve of a control loop under a speed cap; docs/design/qp-solver.md), for tests
  /// and benchmarks.
  [[nodiscard]] long held_cone_solves() const noexcept;

  [[nodiscard]] const SolverSettings& settings() const noexcept;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace cbfstl::qp

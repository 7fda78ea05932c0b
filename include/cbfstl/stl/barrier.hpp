#pragma once
/// \file
/// A specification compiled into the time-varying barrier B(x, t) of method.md sections 3-4:
/// each task (a top-level conjunct G[a,b] psi, F[a,b] psi or psi1 U[a,b] psi2) gets
/// b_i = rho~(psi_i)(x, t) - gamma_i(t), and B is the smooth minimum of the active b_i, with
/// analytic dB/dx and dB/dt. Plain types only: this module does not know the controller.
/// docs/design/stl-barrier.md describes the fragment, the policies and the task switches.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "cbfstl/stl/barrier_settings.hpp"
#include "cbfstl/stl/formula.hpp"
#include "cbfstl/stl/parser.hpp"

namespace cbfstl::stl {

/// A formula outside the barrier fragment. what() is `NAME:LINE:COL: 'sub-formula': why`,
/// then the source line with the sub-formula underlined.
class BarrierCompileError : public SpecError {
 public:
  using SpecError::SpecError;
};

/// What B depends on at one instant.
struct BarrierInput {
  double t = 0.0;                                           ///< specification clock [s]
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();          ///< [x, y, theta] [m, m, rad]
  Eigen::Vector2d user_position = Eigen::Vector2d::Zero();  ///< p_user [m]
  Eigen::Vector2d user_velocity = Eigen::Vector2d::Zero();  ///< v_user [m/s]
};

/// B and its derivatives.
struct BarrierValue {
  double value = 0.0;                                       ///< B(x, t)
  Eigen::RowVector3d d_dx = Eigen::RowVector3d::Zero();     ///< dB/d[x, y, theta]
  Eigen::RowVector2d d_duser = Eigen::RowVector2d::Zero();  ///< dB/dp_user [1/m units]
  double d_dt_explicit = 0.0;                               ///< partial dB/dt (the ramps)
  /// dB/dt seen by the CBF row: d_dt_explicit + d_duser v_user.
  double d_dt = 0.0;
};

enum class TaskKind {
  kEventually,  ///< F[a,b] psi
  kAlways,      ///< G[a,b] psi
  kUntilHold,   ///< psi1 of psi1 U[a,b] psi2: held from t = 0 until the partner completes
  kUntilReach,  ///< psi2 of psi1 U[a,b] psi2: an eventually-task over [a, b]
};

enum class TaskPhase {
  kPending,    ///< not yet activated (o_i = 0)
  kActive,     ///< o_i = 1
  kSatisfied,  ///< switched off after meeting rho >= r (F: at an instant of [a,b]; G: over it)
  kFailed,     ///< switched off without meeting it (deadline passed, or rho < r while held)
};

/// A compiled task (setup data).
struct TaskInfo {
  TaskKind kind = TaskKind::kEventually;
  TimeInterval interval;  ///< [a, b] [s]
  std::string text;       ///< source text of the top-level conjunct
  SourceRange where;      ///< its position
  /// Anytime policy: the task whose end activates this one (-1: active from t = 0).
  int predecessor = -1;
  int partner = -1;        ///< the other half of an until (-1 otherwise)
  double rho_opt = 0.0;    ///< best achievable robustness of psi_i (estimate) [predicate unit]
  bool uses_user = false;  ///< psi_i refers to user.x / user.y
  /// A hard safety task (BarrierSettings::hard_safety): left out of B and enforced as its
  /// own hard row b_i >= 0 (evaluate_task()) by a controller that takes hard rows.
  bool hard = false;
};

/// Run-time state of a task.
struct TaskStatus {
  TaskPhase phase = TaskPhase::kPending;
  double activation_time = std::numeric_limits<double>::quiet_NaN();  ///< t_act [s]
  double end_time = std::numeric_limits<double>::quiet_NaN();         ///< switch-off time [s]
  double gamma0 = 0.0;     ///< gamma(t_act) [predicate unit]
  double gamma_inf = 0.0;  ///< gammaInf [predicate unit]
  /// The ramp's rate: l [1/s] (exponential) or the slope c [predicate unit/s] (linear); 0 for
  /// a task that already met the margin at activation (gamma = r, holding).
  double rate = 0.0;
  /// Smallest rho(psi_i) seen at updates inside [a, b] while active (+inf before).
  double min_robustness = std::numeric_limits<double>::infinity();
  /// Largest rho(psi_i) seen at updates inside [a, b] while active (-inf before).
  double max_robustness = -std::numeric_limits<double>::infinity();
};

class SpecificationBarrier {
 public:
  /// Compiles `spec` (throws BarrierCompileError for a formula outside the fragment, and
  /// cbfstl::Error for invalid settings). Allocates; everything after it does not.
  explicit SpecificationBarrier(const Specification& spec, const BarrierSettings& settings = {});
  ~SpecificationBarrier();
  SpecificationBarrier(SpecificationBarrier&&) noexcept;
  SpecificationBarrier& operator=(SpecificationBarrier&&) noexcept;
  SpecificationBarrier(const SpecificationBarrier&) = delete;
  SpecificationBarrier& operator=(const SpecificationBarrier&) = delete;

  /// Forgets every task state: the next update() starts the clock.
  void reset() noexcept;
  /// Task switches at input.t (call once per control step, before evaluate(), with
  /// non-decreasing times): activations (at the first call, and when a predecessor ends),
  /// event-based completion of eventually-tasks, switch-off of always-tasks after b.
  /// Never throws, never allocates.
  void update(const BarrierInput& input) noexcept;
  /// B, dB/dx, dB/dt at input with the task switches of the last update(). Returns false
  /// (and leaves `out` alone) when no task is active. The first `hard_left_out` tasks of
  /// hard_tasks() are left out of the smooth min, for a controller that enforces them as their
  /// own rows (evaluate_task()). Never throws, never allocates.
  bool evaluate(const BarrierInput& input, BarrierValue& out, int hard_left_out = 0) noexcept;
  /// b_i = rho~(psi_i) - gamma_i(t) of task i alone, with its derivatives, as evaluate() would
  /// give for a specification of that task only. Returns false (out untouched) when task i is
  /// not active. Never throws, never allocates.
  bool evaluate_task(int i, const BarrierInput& input, BarrierValue& out) noexcept;
  /// The tasks with TaskInfo::hard, in task order.
  [[nodiscard]] std::span<const int> hard_tasks() const noexcept;

  [[nodiscard]] int num_tasks() const noexcept;
  [[nodiscard]] const TaskInfo& task(int i) const noexcept;
  [[nodiscard]] const TaskStatus& status(int i) const noexcept;
  [[nodiscard]] bool active(int i) const noexcept;
  /// gamma_i(t) of the current ramp (gamma0 before activation) [predicate unit].
  [[nodiscard]] double gamma(int i, double t) const noexcept;
  /// rho(psi_i) (hard min) at input; with `d_dp`, its (sub)gradient w.r.t. the robot
  /// position. Never allocates.
  double robustness(int i, const BarrierInput& input, Eigen::RowVector2d* d_dp = nullptr) noexcept;
  /// rho~(psi_i) (smooth min), the quantity the barrier uses.
  double smooth_robustness(int i, const BarrierInput& input) noexcept;
  /// Some task refers to the user's position.
  [[nodiscard]] bool uses_user() const noexcept;
  [[nodiscard]] const BarrierSettings& settings() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cbfstl::stl

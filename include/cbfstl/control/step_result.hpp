#pragma once
/// \file
/// What one control step observes and what it reports.

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "cbfstl/cbf/barrier.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/qp/result.hpp"

namespace cbfstl::control {

/// Everything the controller is told at one step. Spans point into the caller's storage.
struct Observation {
  double time = 0.0;                          ///< t [s]
  model::State state = model::State::Zero();  ///< robot [x, y, theta]
  std::optional<cbf::User> user;              ///< the guided user, when perceived
  std::span<const cbf::Person> people{};      ///< other moving people
  std::optional<model::Input> nominal;        ///< optional command to track
};

/// The outcome of a step; every status carries a usable, finite command.
enum class StepStatus {
  kSolved,         ///< every row met, no slack used
  kRelaxed,        ///< hard rows met; STL and/or FOV rows needed slack (see the slacks)
                   ///< (the anticipating rows' slack alone does not count)
  kInfeasible,     ///< the hard rows conflict: the prioritised fallback's command (fallback)
  kSolverFailure,  ///< the solver hit its iteration limit: zero command
  kInvalidInput,   ///< NaN/inf in the observation or a term: zero command
};

[[nodiscard]] std::string_view to_string(StepStatus status) noexcept;

/// What the controller gave up when the hard rows conflicted (StepStatus::kInfeasible),
/// docs/design/controller.md "Fallback".
enum class Fallback {
  kNone,            ///< the hard rows held
  kPeopleRelaxed,   ///< obstacles, the user's row and "never close on the user" held; the
                    ///< people rows were relaxed by StepResult::people_slack, the least needed
  kLeastViolation,  ///< even those conflict: the command that violates them least
  kSteppedAside,    ///< as kPeopleRelaxed, then the command replaced by a step aside that
                    ///< touches no one, or later, within the horizon (step_aside.hpp)
};

[[nodiscard]] std::string_view to_string(Fallback fallback) noexcept;

/// The controller's constraint terms, a fixed set (one Controller member each), in row order;
/// to_string() gives the names results and traces show.
/// kSafetyTasks: the STL barrier's hard safety tasks (cbf::SafetyTaskTerm), written before the
/// soft rows but listed last so that the earlier kinds keep their indices.
enum class TermKind { kObstacles = 0, kPeople, kAnticipation, kFieldOfView, kStl, kSafetyTasks };
inline constexpr int kNumTermKinds = 6;
[[nodiscard]] std::string_view to_string(TermKind kind) noexcept;

struct TermReport {
  int rows = 0;  ///< rows written this step
  /// Smallest barrier value over the term's rows (+inf when it wrote none).
  double min_barrier = std::numeric_limits<double>::infinity();
};

/// An active constraint of the solved QP, named in the controller's terms.
struct ActiveRow {
  enum class Kind { kTermRow, kInputBound, kSpeedCap, kSlackBound };
  Kind kind = Kind::kTermRow;
  TermKind term = TermKind::kObstacles;  ///< for kTermRow
  int index = 0;  ///< row within the term, or the input index for kInputBound
};

struct StepResult {
  StepStatus status = StepStatus::kInvalidInput;
  model::Input input;                         ///< the command u (wheel speeds for Omni3)
  model::Twist twist = model::Twist::Zero();  ///< body twist the command produces
  double planar_speed = 0.0;                  ///< ||v|| [m/s]
  double stl_slack = 0.0;                     ///< slack of the STL row (0 = met)
  double fov_slack = 0.0;                     ///< slack shared by the FOV rows (0 = met)
  /// Slack shared by the anticipating people rows (0 = met).
  double anticipation_slack = 0.0;
  Fallback fallback = Fallback::kNone;
  /// How far the fallback relaxed the people rows (Fallback::kPeopleRelaxed), in barrier
  /// units [m^2]; 0 otherwise.
  double people_slack = 0.0;
  /// The step's cost followed a standstill escape (control::Liveness) instead of the nominal,
  /// with the STL row's slack made cheap; every hard row held as usual.
  bool escaping = false;
  /// A hard safety task (TermKind::kSafetyTasks) the step could not keep: the task index
  /// (BarrierProvider::hard_task) of the row violated most, -1 when every such row held. Only
  /// the least-violation fallback (Fallback::kLeastViolation) can violate one.
  int relaxed_safety_task = -1;
  /// How far that row was violated: (dh/dx)(f + g u) + dh/dt + k h below 0, with the sampled-
  /// data margin [barrier unit/s]; 0 when none was.
  double safety_task_violation = 0.0;
  std::array<TermReport, kNumTermKinds> terms{};
  std::array<ActiveRow, qp::kMaxVariables + qp::kMaxCones> active{};
  int num_active = 0;
  int people_dropped = 0;  ///< people beyond capacity (the farthest are dropped)
  int iterations = 0;      ///< QP iterations
  qp::Status qp_status = qp::Status::kInvalidInput;

  [[nodiscard]] const TermReport& term(TermKind kind) const noexcept {
    return terms[static_cast<int>(kind)];
  }
};

}  // namespace cbfstl::control

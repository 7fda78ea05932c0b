#pragma once
/// \file
/// What the simulator records at every control step: one plain TraceRecord (fixed size, no
/// heap) per step. The io module writes traces out; the metrics read them.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "cbfstl/control/step_result.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/sim/user_view.hpp"

namespace cbfstl::sim {

/// Task slots a record holds (the mission's STL tasks).
inline constexpr int kMaxTraceTasks = 8;
/// Capacity of the compact active-row text, terminating zero included.
inline constexpr int kActiveTextCapacity = 96;

/// One STL task's state at a step, filled by the mission.
struct TaskEntry {
  int name_index = 0;  ///< index into the mission's task names
  bool active = false;
  double gamma = 0.0;       ///< gamma_i(t) of the ramp [predicate units]
  double robustness = 0.0;  ///< rho(psi_i)(x(t)) [predicate units]
  bool done = false;        ///< the task has been satisfied (or has expired)
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The state of record k describes the start of step k; the command is held over
/// [time, time + period).
struct TraceRecord {
  double time = 0.0;                          ///< t [s]
  model::State robot = model::State::Zero();  ///< [x, y, theta] [m, m, rad]
  model::Input input;                         ///< command u (wheel speeds for Omni3)
  model::Twist twist = model::Twist::Zero();  ///< body twist [m/s, m/s, rad/s]
  double planar_speed = 0.0;                  ///< ||v|| [m/s]

  Eigen::Vector2d user_position = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d user_velocity = Eigen::Vector2d::Zero();  ///< [m/s]
  double user_heading = 0.0;                                ///< [rad]
  bool detected = false;  ///< the user has been detected (this step or earlier)
  /// Time since detection [s], the specification clock; NaN before detection.
  double spec_clock = kNaN;

  /// Smallest barrier value per term (control::TermKind order),
  /// +inf when the term wrote no row this step.
  std::array<double, control::kNumTermKinds> min_barrier{};
  std::array<int, control::kNumTermKinds> term_rows{};
  /// Sector rows h1, h2 of the FOV constraint for the true user at this state [m] (signed
  /// distances to the sector's edges; both >= 0 iff the user is in the sector), whether or not
  /// the controller enforced them this step.
  double fov_h1 = kNaN;
  double fov_h2 = kNaN;
  double user_distance = kNaN;  ///< ||q||, robot centre to user [m]
  /// The user's view at this state: user_view(fov_h1, fov_h2, user_distance) with the FOV
  /// constraint's distance band, computed once here by the runner; the metrics, trace.csv's
  /// user.in_view, the report and the video read it.
  UserView user_view = UserView::kOutsideSector;

  double stl_slack = 0.0;
  double fov_slack = 0.0;
  /// The anticipating rows' common slack (StepResult::anticipation_slack) and the fallback's
  /// people slack (StepResult::people_slack).
  double anticipation_slack = 0.0;
  double people_slack = 0.0;
  /// What the controller gave up when the hard rows conflicted (StepResult::fallback).
  control::Fallback fallback = control::Fallback::kNone;
  /// The controller led a standstill escape this step (control::StepResult::escaping).
  bool escaping = false;
  control::StepStatus status = control::StepStatus::kInvalidInput;
  /// The hard safety task the step gave up (StepResult::relaxed_safety_task: the mission's task
  /// index), -1 when none; and by how much [barrier unit/s].
  int relaxed_safety_task = -1;
  double safety_task_violation = 0.0;
  int num_active = 0;  ///< active constraints of the QP
  /// The active constraints as text, e.g. "obstacles[0] people[2] speed_cap input[1]",
  /// truncated with "..." when longer than the buffer.
  std::array<char, kActiveTextCapacity> active_text{};
  int iterations = 0;  ///< QP iterations
  int people_observed = 0;
  int people_dropped = 0;
  /// Wall-clock time of Controller::step [us]; NaN when not recorded. Not deterministic.
  double step_time_us = kNaN;

  std::array<TaskEntry, kMaxTraceTasks> tasks{};
  int num_tasks = 0;  ///< entries of `tasks` in use

  [[nodiscard]] std::string_view active() const noexcept;
};

using Trace = std::vector<TraceRecord>;

/// Writes the compact text of active rows into `out` (zero-terminated, cut with "..." when it
/// does not fit): term rows `obstacles[i]`, `people[i]`, `fov[i]`, `stl[0]`; input bounds
/// `input[i]`; `speed_cap`; slack bounds `slack[j]` with j counted after the inputs (the
/// controller's slack order: 0 = STL, 1 = FOV). Never allocates.
void format_active_rows(const control::StepResult& result,
                        std::array<char, kActiveTextCapacity>& out) noexcept;

}  // namespace cbfstl::sim

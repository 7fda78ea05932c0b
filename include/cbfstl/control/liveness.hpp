#pragma once
/// \file
/// Leaving a standstill (beyond the paper; docs/design/controller.md "Liveness"). A CBF-QP
/// has equilibria away from the goal where the task's row and the safety rows pull exactly
/// against each other (Reis, Aguiar and Tabuada, "Control barrier function-based quadratic
/// programs introduce undesirable asymptotically stable equilibria", IEEE L-CSS 2021): the
/// robot in front of two standing people whose barriers close the gap between them stops there
/// and waits until the task's window ends. Following the deadlock resolution of Grover, Liu
/// and Sycara ("Deadlock analysis and resolution for multi-robot systems", WAFR 2020), which
/// perturbs a deadlocked robot into a free direction, the controller detects the standstill and
/// leads the robot round what blocks it, keeping to one side as the boundary following of the
/// Bug algorithms does (Lumelsky and Stepanov, Algorithmica 1987), until the way the task
/// wants to go is free. The escape acts through the cost only, so every hard row still holds.

#include <span>

#include "cbfstl/cbf/barrier.hpp"

namespace cbfstl::control {

struct LivenessSettings {
  /// Detect and leave standstills; false: the paper's controller, which waits.
  bool enabled = true;
  /// Below this planar speed [m/s] the robot counts as standing, > 0.
  double stop_speed = 0.05;
  /// Standing this long [s] while the STL row needs slack (the specification asks for
  /// progress the robot does not make) starts an escape, > 0.
  double detect_time = 1.0;
  /// A direction counts as free when the robot could move this far [m] along it without any
  /// obstacle or people row (the user's included) going negative, > 0. The escape ends as soon
  /// as the way the task wants to go is free.
  double clear_distance = 1.0;
  /// The escape's speed [m/s], > 0 (capped by the controller's reachable speed).
  double escape_speed = 0.5;
  /// An escape ends after this long [s] even when the way is not free, > 0.
  double max_escape_time = 6.0;
  /// Throws cbfstl::Error naming the field and value.
  void validate() const;
};

/// Directions an escape may take: evenly spaced, the first along the task's progress.
inline constexpr int kEscapeDirections = 16;

/// Which sides of the progress direction a choice may take.
enum class SideRule {
  kPrefer,   ///< any side; directions on `side` count as kSideBonus further along
  kRequire,  ///< only directions on `side` (or straight ahead or back)
};

/// Whether the robot could move `distance` from its position along the unit `direction`
/// without any of the `blockers`' rows going negative, probed every quarter metre with people
/// and obstacles where they are now. `scratch` must hold every blocker's max_rows() samples.
bool way_is_free(const cbf::TermInput& input, const Eigen::Vector2d& direction,
                 std::span<const cbf::BarrierTerm* const> blockers, double distance,
                 std::span<cbf::BarrierSample> scratch) noexcept;

/// Which way to go round what blocks the robot: of kEscapeDirections directions the free
/// ones (way_is_free), the one most along `progress` (the STL row's gradient: the way the
/// task wants to go) under the side rule, `side` +1 (left of progress), -1 (right) or 0 (no
/// preference). Of two equally good, the right one (people in most countries keep right).
/// Returns false when no direction qualifies. Never allocates.
bool choose_escape_direction(const cbf::TermInput& input, const Eigen::Vector2d& progress,
                             std::span<const cbf::BarrierTerm* const> blockers, double distance,
                             int side, SideRule rule, std::span<cbf::BarrierSample> scratch,
                             Eigen::Vector2d& direction) noexcept;

/// +1 when `direction` points left of `progress`, -1 right, 0 along or against it.
[[nodiscard]] int side_of(const Eigen::Vector2d& progress,
                          const Eigen::Vector2d& direction) noexcept;

/// The standstill detector and the state of an escape: the controller's memory across
/// steps. The controller chooses the directions (it has the terms to probe with).
class Liveness {
 public:
  explicit Liveness(const LivenessSettings& settings);

  /// After each step: the time, the robot's commanded planar speed and whether the STL row
  /// needed slack. Returns true when a standstill has lasted detect_time and no escape is
  /// under way: the caller should choose a side and call start().
  bool observe(double t, double planar_speed, bool stl_relaxed) noexcept;
  /// Starts an escape round the `side` (+1 left, -1 right) of the progress direction.
  void start(double t, int side) noexcept;
  /// Whether an escape is under way at t; one that has run max_escape_time ends here.
  bool escaping(double t) noexcept;
  /// Ends the escape (the way is free, or no direction is).
  void stop() noexcept { escaping_ = false; }
  /// The side of the current or last escape: +1 left, -1 right, 0 none yet.
  [[nodiscard]] int side() const noexcept { return side_; }
  [[nodiscard]] const LivenessSettings& settings() const noexcept { return settings_; }
  /// Forgets the standstill, any escape and its side (Controller::reset()).
  void reset() noexcept;

 private:
  LivenessSettings settings_;
  bool standing_ = false;
  double standing_since_ = 0.0;
  bool escaping_ = false;
  double escape_start_ = 0.0;
  int side_ = 0;
};

}  // namespace cbfstl::control

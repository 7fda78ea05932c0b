#pragma once
/// \file
/// The fallback's step aside (docs/design/controller.md "The prioritised fallback", "Stepping
/// aside"). The instantaneous people rows see only distance: their gradient is radial, so when the
/// hard rows leave no way back from a walker (its user and people standing behind the
/// robot), the least relaxation they can ask is to stand still, and a walker slower than the
/// robot walks into it. A sideways step, which the rows value at nothing, is what lets the
/// walker pass. As in the velocity sampling of Reciprocal Velocity Obstacles (van den Berg,
/// Lin and Manocha, ICRA 2008: candidate velocities scored by their time to collision), the
/// fallback scores a fixed set of planar velocities by the time until the robot, holding
/// each, would first touch someone moving at constant velocity, and takes the one that
/// touches latest, if that is later than its own command would, among those that keep every
/// row the fallback holds hard.

#include <Eigen/Core>
#include <array>
#include <span>

#include "cbfstl/cbf/barrier.hpp"

namespace cbfstl::control {

/// Candidate directions of the step aside: evenly spaced from the world x axis.
inline constexpr int kStepAsideDirections = 16;
/// Candidate speeds, as fractions of the robot's reachable speed.
inline constexpr std::array<double, 2> kStepAsideSpeedFractions{0.5, 1.0};

/// The first time t in [0, horizon] at which ||offset + relative_velocity t|| <= distance
/// (offset = robot - person [m], relative_velocity = robot's - person's [m/s], distance [m]
/// where they touch); +infinity when there is none. Already within `distance`: 0 while
/// closing, +infinity while parting (the touch is not made worse).
[[nodiscard]] double time_to_contact(const Eigen::Vector2d& offset,
                                     const Eigen::Vector2d& relative_velocity, double distance,
                                     double horizon) noexcept;

/// The earliest time_to_contact over the people and the user (when not null) for the robot
/// at `position` moving at planar velocity `velocity`, each of them at their own, touching at
/// their radius plus `robot_radius`.
[[nodiscard]] double earliest_contact(const Eigen::Vector2d& position,
                                      const Eigen::Vector2d& velocity,
                                      std::span<const cbf::Person> people, const cbf::User* user,
                                      double robot_radius, double horizon) noexcept;

/// Whether the robot at `position` moving at `velocity` would itself (the person held still)
/// reduce its distance to anyone within their radius plus `clearance` [m].
[[nodiscard]] bool closes_on_someone(const Eigen::Vector2d& position,
                                     const Eigen::Vector2d& velocity,
                                     std::span<const cbf::Person> people,
                                     double clearance) noexcept;

/// Candidate `index` in [0, kStepAsideDirections * kStepAsideSpeedFractions.size()): its
/// planar velocity at `reachable_speed` [m/s].
[[nodiscard]] Eigen::Vector2d step_aside_candidate(int index, double reachable_speed) noexcept;

}  // namespace cbfstl::control

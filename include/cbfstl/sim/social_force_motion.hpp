#pragma once
/// \file
/// Pedestrians as social force agents (pedestrians.model: social_force): every crowd member
/// walks its own route at its own speed and reacts, by the law of cbfstl/sim/social_force.hpp,
/// to the other members, the static obstacles, the robot and the user.
/// - A scripted walker appears at its start time at its first waypoint and heads for the
///   next waypoints in turn at each leg's speed; at the last one it stands (slowing down
///   within arrival_distance), disappears, or walks on with its last leg's velocity. It is
///   absent after its end time.
/// - A recorded person appears at its first sample's time and place and walks to its last
///   sample's position at its recording's mean speed (path length / duration), disappearing
///   on arrival or at its recorded end time plus track_end_slack.
/// Agents appear at the first step at or after their start, but not into a body they see:
/// while the robot (if robot_visible) or the user (if user_visible) comes within 0.2 m of an
/// agent's first position, it waits and enters when the place is clear, as a person arriving there
/// would have stopped short (a recording's track may begin anywhere its tracker first saw someone,
/// inside the robot too; a reactive person cannot be there). Each period is integrated by
/// semi-implicit Euler in sub-steps of at most kMaxSubstep, speed capped at max_speed_factor
/// times the agent's fastest leg (at least kStepAsideSpeed). Nothing is random: a crowd, a
/// world and the same surroundings give the same motion.

#include <span>
#include <vector>

#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/sim/crowd_motion.hpp"
#include "cbfstl/sim/pedestrians.hpp"
#include "cbfstl/sim/social_force.hpp"

namespace cbfstl::sim {

/// Longest integration sub-step [s]: the body force's stiffness (k/m = 1500 1/s^2) needs
/// h sqrt(k/m) well below 2 for semi-implicit Euler; 0.01 s gives 0.39.
inline constexpr double kMaxSubstep = 0.01;

class SocialForceMotion final : public CrowdMotion {
 public:
  /// Validates the settings (throws cbfstl::Error). The routes are taken from `crowd` (it
  /// need not outlive the motion); the obstacles are copied (polygons counter-clockwise, as
  /// sim::World keeps them).
  SocialForceMotion(const Crowd& crowd, cbf::StaticObstacles obstacles,
                    const SocialForceSettings& settings);

  [[nodiscard]] int size() const noexcept override { return static_cast<int>(agents_.size()); }
  void reset(double t0) override;
  void sample(double t, std::span<PedestrianSample> out) noexcept override;
  void advance(double t, double dt, const Surroundings& surroundings) noexcept override;

  [[nodiscard]] const SocialForceSettings& settings() const noexcept { return settings_; }

 private:
  enum class Phase { kWaiting, kWalking, kDone };
  struct Agent {
    // The route (built at construction): a walker's waypoints, or a track's first and last
    // positions with its mean speed on the leg between them.
    std::vector<Waypoint> route;
    EndBehavior at_end = EndBehavior::kStand;
    double radius = kCalibrationRadius;
    double appear_time = 0.0;  // [s]
    double vanish_time = 0.0;  // [s], +inf = never
    double max_speed = 0.0;    // [m/s]
    Phase phase = Phase::kWaiting;
    std::size_t next = 0;     // index of the waypoint walked to
    bool walking_on = false;  // past the last waypoint with kContinue
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  };

  // Agents whose time has come appear where their first position is clear of the bodies
  // they see (as of the last advance(); none before the first); those past their vanish time
  // disappear.
  void update_presence(double t) noexcept;
  [[nodiscard]] bool entry_blocked(const Agent& agent) const noexcept;
  [[nodiscard]] Eigen::Vector2d desired_velocity(const Agent& agent) const noexcept;
  // Waypoint reached: the next one, or the end behaviour.
  void update_route(Agent& agent) const noexcept;
  void substep(double h, const Surroundings& surroundings, double elapsed) noexcept;

  cbf::StaticObstacles obstacles_;
  SocialForceSettings settings_;
  std::vector<Agent> agents_;
  std::vector<Eigen::Vector2d> accelerations_;  // one per agent, reused every sub-step
  Surroundings surroundings_;                   // the robot and the user as of the last advance()
  bool has_surroundings_ = false;
};

}  // namespace cbfstl::sim

#include "cbfstl/sim/social_force_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cbfstl::sim {
namespace {

// A recording's mean walking speed: its path length over its duration [m/s] (0 for a
// single sample).
double mean_speed(const TrackPedestrian& track) noexcept {
  const std::vector<TrackSample>& samples = track.samples();
  double length = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    length += (samples[k].position - samples[k - 1].position).norm();
  }
  const double duration = track.end_time() - track.start_time();
  return duration > 0.0 ? length / duration : 0.0;
}

// The fastest leg of a route, the last waypoint's (unused) speed aside [m/s].
double fastest_leg(const std::vector<Waypoint>& route) noexcept {
  double fastest = 0.0;
  for (std::size_t k = 0; k + 1 < route.size(); ++k) fastest = std::max(fastest, route[k].speed);
  return fastest;
}

}  // namespace

SocialForceMotion::SocialForceMotion(const Crowd& crowd, cbf::StaticObstacles obstacles,
                                     const SocialForceSettings& settings)
    : obstacles_(std::move(obstacles)), settings_(settings) {
  settings_.validate();
  const double never = std::numeric_limits<double>::infinity();
  agents_.reserve(static_cast<std::size_t>(crowd.size()));
  for (const ScriptedPedestrian& walker : crowd.scripted()) {
    const ScriptedPedestrianSettings& s = walker.settings();
    Agent agent;
    agent.route = s.waypoints;
    agent.at_end = s.at_end;
    agent.radius = s.radius;
    agent.appear_time = s.start_time;
    agent.vanish_time = s.end_time;
    agents_.push_back(std::move(agent));
  }
  for (const TrackPedestrian& track : crowd.tracks()) {
    Agent agent;
    agent.route = {Waypoint{track.samples().front().position, mean_speed(track)},
                   Waypoint{track.samples().back().position, 0.0}};
    agent.at_end = EndBehavior::kDisappear;
    agent.radius = track.radius();
    agent.appear_time = track.start_time();
    agent.vanish_time = track.end_time() + settings_.track_end_slack;
    agents_.push_back(std::move(agent));
  }
  for (Agent& agent : agents_) {
    agent.max_speed =
        std::max(settings_.max_speed_factor * fastest_leg(agent.route), kStepAsideSpeed);
    if (!(agent.vanish_time >= agent.appear_time)) agent.vanish_time = never;
  }
  accelerations_.assign(agents_.size(), Eigen::Vector2d::Zero());
  reset(0.0);
}

void SocialForceMotion::reset(double t0) {
  for (Agent& agent : agents_) {
    agent.phase = Phase::kWaiting;
    agent.next = 0;
    agent.walking_on = false;
    agent.position = agent.route.front().position;
    agent.velocity.setZero();
  }
  has_surroundings_ = false;
  update_presence(t0);
}

void SocialForceMotion::update_presence(double t) noexcept {
  for (Agent& agent : agents_) {
    if (agent.phase == Phase::kWaiting && t >= agent.appear_time && !entry_blocked(agent)) {
      agent.phase = Phase::kWalking;
      agent.position = agent.route.front().position;
      agent.next = agent.route.size() > 1 ? 1 : 0;
      update_route(agent);
      // People walk into the scene: they start at the speed they want.
      if (agent.phase == Phase::kWalking) agent.velocity = desired_velocity(agent);
    }
    // One kept out past its vanish time never enters.
    if (agent.phase != Phase::kDone && t > agent.vanish_time) agent.phase = Phase::kDone;
  }
}

bool SocialForceMotion::entry_blocked(const Agent& agent) const noexcept {
  // The gap an entering person leaves to a body [m]: more than robot and person close in a
  // step at walking speeds (a touch one step after entering would be a contact of its own).
  constexpr double kEntryGap = 0.2;
  if (!has_surroundings_) return false;
  const Eigen::Vector2d& entry = agent.route.front().position;
  const Surroundings& s = surroundings_;
  const bool on_robot = settings_.robot_visible && (entry - s.robot_position).norm() <
                                                       agent.radius + s.robot_radius + kEntryGap;
  const bool on_user = settings_.user_visible &&
                       (entry - s.user_position).norm() < agent.radius + s.user_radius + kEntryGap;
  return on_robot || on_user;
}

Eigen::Vector2d SocialForceMotion::desired_velocity(const Agent& agent) const noexcept {
  const std::vector<Waypoint>& route = agent.route;
  if (agent.walking_on) {
    const Eigen::Vector2d leg = route.back().position - route[route.size() - 2].position;
    const double length = leg.norm();
    return length > 0.0 ? Eigen::Vector2d(leg * (route[route.size() - 2].speed / length))
                        : Eigen::Vector2d::Zero();
  }
  const Eigen::Vector2d offset = route[agent.next].position - agent.position;
  const double distance = offset.norm();
  if (!(distance > 0.0)) return Eigen::Vector2d::Zero();
  // The speed of the leg leaving the previous waypoint; a one-waypoint walker returns to its
  // place at the step-aside speed.
  double speed = agent.next > 0 ? route[agent.next - 1].speed : kStepAsideSpeed;
  const bool last = agent.next + 1 == route.size();
  if (last && agent.at_end == EndBehavior::kStand) {
    speed *= std::min(1.0, distance / settings_.arrival_distance);
  }
  return offset * (speed / distance);
}

void SocialForceMotion::update_route(Agent& agent) const noexcept {
  if (agent.walking_on) return;
  const std::vector<Waypoint>& route = agent.route;
  while ((route[agent.next].position - agent.position).norm() <= settings_.arrival_distance) {
    if (agent.next + 1 < route.size()) {
      ++agent.next;
      continue;
    }
    if (agent.at_end == EndBehavior::kDisappear) agent.phase = Phase::kDone;
    if (agent.at_end == EndBehavior::kContinue && route.size() > 1) agent.walking_on = true;
    return;
  }
}

void SocialForceMotion::sample(double t, std::span<PedestrianSample> out) noexcept {
  update_presence(t);
  const std::size_t n = std::min(out.size(), agents_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& agent = agents_[i];
    PedestrianSample& s = out[i];
    s.present = agent.phase == Phase::kWalking;
    s.person.position = agent.position;
    s.person.velocity = s.present ? agent.velocity : Eigen::Vector2d::Zero();
    s.person.radius = agent.radius;
  }
}

void SocialForceMotion::advance(double t, double dt, const Surroundings& surroundings) noexcept {
  surroundings_ = surroundings;
  has_surroundings_ = true;
  update_presence(t);
  if (!(dt > 0.0)) return;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / kMaxSubstep - 1e-9)));
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) substep(h, surroundings, k * h);
  update_presence(t + dt);
}

void SocialForceMotion::substep(double h, const Surroundings& surroundings,
                                double elapsed) noexcept {
  // The robot and the user move on at their velocity of the step's start.
  const AgentState robot{surroundings.robot_position + elapsed * surroundings.robot_velocity,
                         surroundings.robot_velocity, surroundings.robot_radius};
  const AgentState user{surroundings.user_position + elapsed * surroundings.user_velocity,
                        surroundings.user_velocity, surroundings.user_radius};
  const std::size_t n = agents_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& agent = agents_[i];
    if (agent.phase != Phase::kWalking) continue;
    const AgentState self{agent.position, agent.velocity, agent.radius};
    Eigen::Vector2d a = (desired_velocity(agent) - agent.velocity) / settings_.tau;
    a += obstacle_acceleration(settings_, self, obstacles_);
    for (std::size_t j = 0; j < n; ++j) {
      const Agent& other = agents_[j];
      if (j == i || other.phase != Phase::kWalking) continue;
      a +=
          interaction_acceleration(settings_, self, {other.position, other.velocity, other.radius});
    }
    if (settings_.robot_visible) a += interaction_acceleration(settings_, self, robot);
    if (settings_.user_visible) a += interaction_acceleration(settings_, self, user);
    accelerations_[i] = a;
  }
  // Semi-implicit Euler: the new velocity (capped) moves the position.
  for (std::size_t i = 0; i < n; ++i) {
    Agent& agent = agents_[i];
    if (agent.phase != Phase::kWalking) continue;
    agent.velocity += h * accelerations_[i];
    const double speed = agent.velocity.norm();
    if (speed > agent.max_speed) agent.velocity *= agent.max_speed / speed;
    agent.position += h * agent.velocity;
    update_route(agent);
  }
}

}  // namespace cbfstl::sim

#include "cbfstl/sim/reactive_replay.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/sim/social_force_motion.hpp"
#include "common/setting_check.hpp"

namespace cbfstl::sim {

void ReactiveReplaySettings::validate() const {
  cbfstl::internal::SettingCheck("reactive_replay").positive("return_time", return_time);
}

ReactiveReplayMotion::ReactiveReplayMotion(const Crowd& crowd,
                                           const SocialForceSettings& interaction,
                                           const ReactiveReplaySettings& settings)
    : crowd_(crowd),
      interaction_(interaction),
      settings_(settings),
      members_(static_cast<std::size_t>(crowd.size())) {
  interaction_.validate();
  settings_.validate();
}

void ReactiveReplayMotion::reset(double t0) {
  for (Member& member : members_) member = Member{};
  update_presence(t0);
}

void ReactiveReplayMotion::update_presence(double t) noexcept {
  for (std::size_t i = 0; i < members_.size(); ++i) {
    Member& member = members_[i];
    const bool present = crowd_.member(i, t).present;
    if (present != member.present) member = Member{.present = present};
  }
}

void ReactiveReplayMotion::sample(double t, std::span<PedestrianSample> out) noexcept {
  update_presence(t);
  const std::size_t n = std::min(out.size(), members_.size());
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = crowd_.member(i, t);
    if (!out[i].present) continue;
    out[i].person.position += members_[i].displacement;
    out[i].person.velocity += members_[i].displacement_velocity;
  }
}

void ReactiveReplayMotion::advance(double t, double dt, const Surroundings& surroundings) noexcept {
  update_presence(t);
  if (!(dt > 0.0)) return;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / kMaxSubstep - 1e-9)));
  const double h = dt / substeps;
  const double tau = interaction_.tau;
  const double return_rate = 1.0 / settings_.return_time;
  for (int k = 0; k < substeps; ++k) {
    const double elapsed = k * h;
    const AgentState robot{surroundings.robot_position + elapsed * surroundings.robot_velocity,
                           surroundings.robot_velocity, surroundings.robot_radius};
    const AgentState user{surroundings.user_position + elapsed * surroundings.user_velocity,
                          surroundings.user_velocity, surroundings.user_radius};
    for (std::size_t i = 0; i < members_.size(); ++i) {
      Member& member = members_[i];
      if (!member.present) continue;
      const PedestrianSample recorded = crowd_.member(i, t + elapsed);
      if (!recorded.present) continue;
      const AgentState self{recorded.person.position + member.displacement,
                            recorded.person.velocity + member.displacement_velocity,
                            recorded.person.radius};
      Eigen::Vector2d a = -(member.displacement * return_rate + member.displacement_velocity) / tau;
      if (interaction_.robot_visible) a += interaction_acceleration(interaction_, self, robot);
      if (interaction_.user_visible) a += interaction_acceleration(interaction_, self, user);
      // Semi-implicit Euler on delta; the cap is on the person's own speed v_rec + delta'.
      member.displacement_velocity += h * a;
      const Eigen::Vector2d velocity = recorded.person.velocity + member.displacement_velocity;
      const double cap = std::max(interaction_.max_speed_factor * recorded.person.velocity.norm(),
                                  kStepAsideSpeed);
      const double speed = velocity.norm();
      if (speed > cap) {
        member.displacement_velocity = velocity * (cap / speed) - recorded.person.velocity;
      }
      member.displacement += h * member.displacement_velocity;
    }
  }
  // Presence changes only at the times the runner samples: t + dt computed here may differ
  // from the next step's t in the last bit, which must not look like a new appearance.
}

}  // namespace cbfstl::sim

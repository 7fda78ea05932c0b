#include "cbfstl/sim/crowd_models.hpp"

#include "cbfstl/sim/social_force_motion.hpp"

namespace cbfstl::sim {

void CrowdMotionSettings::validate() const {
  social_force.validate();
  reactive_replay.validate();
}

std::unique_ptr<CrowdMotion> make_crowd_motion(const CrowdMotionSettings& settings,
                                               const Crowd& crowd,
                                               const cbf::StaticObstacles& obstacles) {
  settings.validate();
  switch (settings.model) {
    case PedestrianModel::kSocialForce:
      return std::make_unique<SocialForceMotion>(crowd, obstacles, settings.social_force);
    case PedestrianModel::kReactiveReplay:
      return std::make_unique<ReactiveReplayMotion>(crowd, settings.social_force,
                                                    settings.reactive_replay);
    case PedestrianModel::kReplay:
    case PedestrianModel::kNone:  // an empty crowd (the scenario loader leaves it out)
      break;
  }
  return std::make_unique<ReplayMotion>(crowd);
}

}  // namespace cbfstl::sim

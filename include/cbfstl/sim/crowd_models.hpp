#pragma once
/// \file
/// The choice of how a run's pedestrians move (`pedestrians.model` in a scenario) and the
/// CrowdMotion it builds: the closed-form replay (the default, seeing nobody), social force
/// agents (cbfstl/sim/social_force_motion.hpp) or replayed people who give way
/// (cbfstl/sim/reactive_replay.hpp).

#include <memory>

#include "cbfstl/cbf/obstacles.hpp"
#include "cbfstl/sim/crowd_motion.hpp"
#include "cbfstl/sim/pedestrians.hpp"
#include "cbfstl/sim/reactive_replay.hpp"
#include "cbfstl/sim/social_force.hpp"

namespace cbfstl::sim {

enum class PedestrianModel {
  kReplay,          ///< scripts and recordings as they are (ReplayMotion)
  kSocialForce,     ///< every member a social force agent (SocialForceMotion)
  kReactiveReplay,  ///< recordings that give way to the robot and the user
  /// Nobody: the scenario's pedestrians left out (the same episode without people, the
  /// baseline of time to goal and path length). The scenario loader empties the crowd.
  kNone,
};

struct CrowdMotionSettings {
  PedestrianModel model = PedestrianModel::kReplay;
  /// The law and the walking model; reactive_replay uses its tau, law, speed cap and
  /// visibility too.
  SocialForceSettings social_force;
  ReactiveReplaySettings reactive_replay;
  /// Validates both sections whichever model is chosen (throws cbfstl::Error).
  void validate() const;
};

/// The motion `settings.model` names for `crowd` (not owned; it must outlive the motion)
/// among `obstacles` (copied; used by social_force only). Validates (throws cbfstl::Error).
[[nodiscard]] std::unique_ptr<CrowdMotion> make_crowd_motion(const CrowdMotionSettings& settings,
                                                             const Crowd& crowd,
                                                             const cbf::StaticObstacles& obstacles);

}  // namespace cbfstl::sim

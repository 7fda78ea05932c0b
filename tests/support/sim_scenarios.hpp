#pragma once
// A small reach-goal scenario for runner tests: Omni3 at the origin, a goal 7 m ahead, a disc
// next to the straight line, a pedestrian crossing the path, and a user who starts 5 m behind
// and walks up until the robot detects them.

#include <memory>

#include "cbfstl/control/controller.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/sim/runner.hpp"
#include "cbfstl/sim/world.hpp"
#include "support/sim_missions.hpp"

namespace cbfstl::test {

struct ReachScenario {
  ReachScenario();

  model::Omni3 omni;
  sim::World world;
  sim::Crowd crowd;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<ReachPlaceMission> mission;
  sim::FollowerSettings follower;
  sim::DetectionSettings detection;
  sim::RunnerSettings runner;
  sim::RunnerInitial initial;
  Eigen::Vector2d goal{7.0, 0.0};
};

}  // namespace cbfstl::test

#include "support/sim_scenarios.hpp"

#include <vector>

namespace cbfstl::test {

ReachScenario::ReachScenario() {
  world.add_disc({{3.5, 0.4}, 0.5});
  std::vector<sim::ScriptedPedestrian> walkers;
  // Crosses the line y = 0 at x = 5 from below at 0.8 m/s, reaching it at t = 8.75 s, about
  // when the robot gets there.
  walkers.push_back(sim::ScriptedPedestrian::constant_velocity({5.0, -7.0}, {0.0, 0.8}, 0.25));
  crowd = sim::Crowd(std::move(walkers), {});

  control::ControllerSettings settings;
  settings.max_speed = 1.0;
  settings.sampling_period = 0.02;
  // The paper's controller: the runner tests pin its behaviour (a test that wants the
  // anticipating rows replaces the controller).
  settings.anticipation.horizon = 0.0;
  controller = std::make_unique<control::Controller>(omni, world.obstacles(), settings);

  cbf::ReachGoalBarrierSettings goal_settings;
  goal_settings.goal = goal;
  goal_settings.epsilon = 0.3;
  goal_settings.gamma0 = -8.0;  // below rho = 0.3 - 7 at the start
  goal_settings.gamma_inf = 0.2;
  goal_settings.rate = 0.2;
  mission = std::make_unique<ReachPlaceMission>(goal_settings);

  runner.period = 0.02;
  runner.duration = 30.0;
  runner.seed = 11;
  initial.robot = model::State(0.0, 0.0, 0.0);
  initial.user.position = Eigen::Vector2d(-5.0, 0.0);
}

}  // namespace cbfstl::test

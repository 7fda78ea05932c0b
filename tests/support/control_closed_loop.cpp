#include "support/control_closed_loop.hpp"

#include <cmath>
#include <numbers>

namespace cbfstl::test {

model::State integrate(const model::RobotModel& model, const model::State& x, const model::Input& u,
                       double dt, int substeps) {
  model::State s = x;
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    const model::State k1 = model.state_derivative(s, u);
    const model::State k2 = model.state_derivative(s + 0.5 * h * k1, u);
    const model::State k3 = model.state_derivative(s + 0.5 * h * k2, u);
    const model::State k4 = model.state_derivative(s + h * k3, u);
    s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

cbf::Person Walker::at(double t) const {
  cbf::Person p = person;
  p.position += t * person.velocity;
  return p;
}

void Follower::advance(const model::State& robot, double dt, std::mt19937& rng) {
  // Move with the velocity the controller observed (zero-order hold), then choose the next.
  position += dt * velocity;
  const double heading = robot.z() + bearing;
  const Eigen::Vector2d slot =
      robot.head<2>() + distance * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  std::normal_distribution<double> jitter(0.0, noise);
  Eigen::Vector2d wanted = gain * (slot - position) + Eigen::Vector2d(jitter(rng), jitter(rng));
  if (wanted.norm() > max_speed) wanted *= max_speed / wanted.norm();
  velocity = wanted;
}

RandomWorld make_random_world(std::mt19937& rng, int num_discs, int num_walkers, double clearance) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomWorld world;
  const double heading = 2.0 * std::numbers::pi * unit(rng);
  world.start = model::State(0.0, 0.0, heading + std::numbers::pi * (unit(rng) - 0.5));
  const double range = 6.0 + 3.0 * unit(rng);
  world.goal = range * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d along = world.goal.normalized();
  const Eigen::Vector2d across(-along.y(), along.x());

  while (static_cast<int>(world.obstacles.discs.size()) < num_discs) {
    cbf::Disc d;
    d.radius = 0.2 + 0.4 * unit(rng);
    d.center = (0.2 + 0.6 * unit(rng)) * world.goal + (unit(rng) - 0.5) * 2.0 * across;
    if ((d.center - world.start.head<2>()).norm() < d.radius + clearance) continue;
    if ((d.center - world.goal).norm() < d.radius + clearance) continue;
    world.obstacles.discs.push_back(d);
  }
  for (int i = 0; i < num_walkers; ++i) {
    Walker w;
    const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
    const double speed = 0.3 + 0.5 * unit(rng);
    w.person.radius = 0.25;
    w.person.position =
        (0.2 + 0.6 * unit(rng)) * world.goal + side * (2.0 + 3.0 * unit(rng)) * across;
    w.person.velocity = -side * speed * across;
    world.walkers.push_back(w);
  }
  return world;
}

}  // namespace cbfstl::test

#include "cbfstl/sim/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "sim/record_time.hpp"

namespace cbfstl::sim {
namespace {

// The robot's velocity in the world frame over record k's step [m/s]: the body twist's
// linear part turned by the heading.
Eigen::Vector2d world_velocity(const TraceRecord& r) {
  const double c = std::cos(r.robot.z());
  const double s = std::sin(r.robot.z());
  const double vx = r.twist.x();
  const double vy = r.twist.y();
  return {c * vx - s * vy, s * vx + c * vy};
}

// Tracks the open contact with one thing (obstacles, a pedestrian, the user) across records.
class ContactTracker {
 public:
  ContactTracker(std::span<const TraceRecord> trace, const MetricsSettings& settings,
                 ContactMetrics& out)
      : trace_(trace), settings_(settings), out_(out) {}

  // One record's clearance to one thing. `present_before`: it was in the scene at record k - 1;
  // `p_other`: its centre at k (unused for obstacles). Returns the contact it starts, if any.
  Contact* update(int& open, std::size_t k, ClearanceTo with, int person, double clearance,
                  bool present_before, const Eigen::Vector2d& p_other,
                  const Eigen::Vector2d& v_other) {
    if (!(clearance < 0.0)) {
      open = -1;
      return nullptr;
    }
    if (open >= 0) {
      Contact& c = out_.contacts[static_cast<std::size_t>(open)];
      ++c.steps;
      c.duration += internal::record_duration(trace_, k);
      c.min_clearance = std::min(c.min_clearance, clearance);
      return nullptr;
    }
    // The onset: the step that led into it is record k - 1's (the first record's own at 0).
    const TraceRecord& before = trace_[k > 0 ? k - 1 : 0];
    Contact c;
    c.with = with;
    c.person = person;
    c.start_step = static_cast<int>(k);
    c.steps = 1;
    c.start_time = trace_[k].time;
    c.duration = internal::record_duration(trace_, k);
    c.robot_speed = before.planar_speed;
    c.status = before.status;
    c.onset_clearance = clearance;
    c.min_clearance = clearance;
    if (with == ClearanceTo::kObstacle) {
      c.cause = ContactCause::kRobotMovedInto;
    } else if (k == 0 || !present_before) {
      c.cause = ContactCause::kAppearedOnRobot;
    } else {
      const Eigen::Vector2d towards = (p_other - trace_[k].robot.head<2>()).normalized();
      const bool standing = before.planar_speed < settings_.standing_speed;
      // Who closed the gap: the robot's speed towards the person against the person's towards
      // the robot. A robot creeping at a runner did not run into it.
      const double robot_closing = world_velocity(before).dot(towards);
      const double other_closing = -v_other.dot(towards);
      c.cause = standing || robot_closing <= other_closing ? ContactCause::kWalkedIntoRobot
                                                           : ContactCause::kRobotMovedInto;
    }
    open = static_cast<int>(out_.contacts.size());
    out_.contacts.push_back(std::move(c));
    return &out_.contacts.back();
  }

 private:
  std::span<const TraceRecord> trace_;
  const MetricsSettings& settings_;
  ContactMetrics& out_;
};

}  // namespace

std::string_view to_string(ContactCause cause) noexcept {
  switch (cause) {
    case ContactCause::kAppearedOnRobot:
      return "appeared_on_robot";
    case ContactCause::kWalkedIntoRobot:
      return "walked_into_robot";
    case ContactCause::kRobotMovedInto:
      return "robot_moved_into";
  }
  return "unknown";
}

std::string_view to_string(ClearanceTo with) noexcept {
  switch (with) {
    case ClearanceTo::kObstacle:
      return "obstacle";
    case ClearanceTo::kPedestrian:
      return "pedestrian";
    case ClearanceTo::kUser:
      return "user";
  }
  return "unknown";
}

ContactMetrics find_contacts(std::span<const TraceRecord> trace, const World& world,
                             const CrowdRecord* people, const MetricsSettings& settings) {
  settings.validate();
  if (people != nullptr) people->require_steps(trace.size(), "contacts");
  ContactMetrics out;
  ContactTracker tracker(trace, settings, out);
  const std::size_t num_people =
      people != nullptr ? static_cast<std::size_t>(people->num_people()) : 0;
  std::vector<int> open_obstacle(static_cast<std::size_t>(world.num_obstacles()), -1);
  int open_user = -1;
  std::vector<int> open_person(num_people, -1);

  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TraceRecord& r = trace[k];
    const std::span<const PedestrianSample> now =
        people != nullptr ? people->step(k) : std::span<const PedestrianSample>{};
    const StepClearance c =
        step_clearance(r, world, now, settings.robot_radius, settings.user_radius);
    const Eigen::Vector2d p = r.robot.head<2>();
    // Each obstacle on its own, so that touching two at once (a crate against a wall) is two
    // contacts; the one step_clearance found nearest is the same number as here.
    for (std::size_t i = 0; i < open_obstacle.size(); ++i) {
      const int index = static_cast<int>(i);
      const double clearance = world.distance_to_obstacle(index, p) - settings.robot_radius;
      Contact* started =
          tracker.update(open_obstacle[i], k, ClearanceTo::kObstacle, -1, clearance, true, {}, {});
      if (started != nullptr) started->obstacle = world.obstacle_name(index);
    }
    for (std::size_t i = 0; i < num_people; ++i) {
      const PedestrianSample& sample = now[i];
      const double clearance = sample.present
                                   ? disc_clearance(p, settings.robot_radius,
                                                    sample.person.position, sample.person.radius)
                                   : StepClearance::kInf;
      const bool present_before = k > 0 && people->step(k - 1)[i].present;
      tracker.update(open_person[i], k, ClearanceTo::kPedestrian, static_cast<int>(i), clearance,
                     present_before, sample.person.position, sample.person.velocity);
    }
    tracker.update(open_user, k, ClearanceTo::kUser, -1, c.user, true, r.user_position,
                   r.user_velocity);
  }

  for (const Contact& contact : out.contacts) {
    switch (contact.with) {
      case ClearanceTo::kObstacle:
        ++out.obstacle;
        break;
      case ClearanceTo::kPedestrian:
        ++out.pedestrian_by_cause[static_cast<std::size_t>(contact.cause)];
        break;
      case ClearanceTo::kUser:
        ++out.user;
        break;
    }
    if (contact.cause == ContactCause::kRobotMovedInto) ++out.robot_caused;
  }
  return out;
}

}  // namespace cbfstl::sim

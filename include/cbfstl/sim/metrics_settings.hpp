#pragma once
/// \file
/// What the run's analysis needs besides the trace: body radii, the guiding phase, the mission's
/// reach tasks, and the thresholds of the social-navigation
/// metrics. Every analysis (metrics, contacts, path, proxemics, user view, events) reads this
/// one struct, so one physical parameter has one setting.

#include <limits>
#include <vector>

namespace cbfstl::sim {

struct MetricsSettings {
  /// The bodies: a run copies them from control::ControllerSettings::robot_radius and
  /// FollowerSettings::radius, the values its controller and its pedestrians used.
  double robot_radius = 0.3;  ///< R [m], > 0
  double user_radius = 0.25;  ///< [m], > 0
  /// Interval [view_from, view_to] of the in-view ratio, on the trace's time axis [s].
  double view_from = 0.0;
  double view_to = std::numeric_limits<double>::infinity();
  /// Name indices (TaskEntry::name_index) of the mission's reach tasks (eventually, and the
  /// reach half of an until): the time to goal ends when the last of them is done, freezing
  /// counts while one of them is active and not done, the path's legs end where they are done.
  std::vector<int> reach_tasks;
  /// The robot counts as standing below this planar speed [m/s], > 0: freezing, and a contact
  /// the robot did not drive into. 1 cm/s: a robot this slow looks still, while the
  /// exponential final approach of a reach task (the reference scenario creeps below 5 cm/s for
  /// up to 22 s before each goal) still counts as moving for most of its length.
  double standing_speed = 0.01;
  /// Hall's proxemic radii, measured between centres [m]: intimate 0.45, personal 1.2.
  double intimate_distance = 0.45;
  double personal_distance = 1.2;

  /// Throws cbfstl::Error naming the field and the value.
  void validate() const;
};

}  // namespace cbfstl::sim

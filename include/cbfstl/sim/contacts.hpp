#pragma once
/// \file
/// Contacts of a run with attribution: who touched whom. A contact is a contiguous stretch of
/// records with a negative clearance (sim/clearance.hpp) to the same thing: one obstacle (a
/// disc, a wall polyline or a polygon, World::obstacle_name), one pedestrian (by crowd index)
/// or the user. Contacts with different things may overlap in time: each is its own. Contacts with
/// people are classed by what happened at the onset, so that a reader can tell "the robot hit
/// someone" from "someone walked into a standing robot" (the distinction HuNavSim draws as
/// robot_on_person_collision / person_on_robot_collision):
/// - appeared_on_robot: the person was absent the record before (or the onset is the first
///   record): it came into the scene already overlapping, e.g. a recorded track that starts
///   inside the robot;
/// - walked_into_robot: over the step that led into the contact (record onset - 1) the robot
///   stood (planar speed < MetricsSettings::standing_speed) or closed the gap no faster than
///   the person did (v_robot . u <= -v_person . u, u the unit vector from the robot to the
///   person at the onset, v_person the person's velocity there);
/// - robot_moved_into: otherwise, the robot did most of the closing.
/// Obstacles do not move: a contact with them is always robot_moved_into.

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cbfstl/control/step_result.hpp"
#include "cbfstl/sim/clearance.hpp"
#include "cbfstl/sim/crowd_record.hpp"
#include "cbfstl/sim/metrics_settings.hpp"
#include "cbfstl/sim/trace.hpp"
#include "cbfstl/sim/world.hpp"

namespace cbfstl::sim {

enum class ContactCause {
  kAppearedOnRobot,  ///< the person entered the scene already in contact
  kWalkedIntoRobot,  ///< the robot stood or moved away: the person walked into it
  kRobotMovedInto,   ///< the robot moved towards the person (or into an obstacle)
};
inline constexpr int kNumContactCauses = 3;

/// "appeared_on_robot", "walked_into_robot", "robot_moved_into" (summary.json, events.json).
[[nodiscard]] std::string_view to_string(ContactCause cause) noexcept;
/// "obstacle", "pedestrian", "user" (events.json's `with`).
[[nodiscard]] std::string_view to_string(ClearanceTo with) noexcept;

struct Contact {
  ClearanceTo with = ClearanceTo::kPedestrian;
  int person = -1;  ///< the pedestrian's crowd index; -1 for the user and obstacles
  /// The obstacle's name in the scenario (World::obstacle_name, e.g. `world.discs[0]`); empty
  /// for people.
  std::string obstacle;
  ContactCause cause = ContactCause::kRobotMovedInto;
  int start_step = 0;       ///< the onset record's index
  int steps = 0;            ///< records in contact
  double start_time = 0.0;  ///< the onset record's time [s]
  /// Sum of the contact records' durations (internal::record_duration) [s].
  double duration = 0.0;
  /// Planar speed of the step that led into the contact (record start_step - 1; the onset's
  /// own at the first record) [m/s].
  double robot_speed = 0.0;
  /// Controller status of that step: whether the controller had to give something up.
  control::StepStatus status = control::StepStatus::kSolved;
  double onset_clearance = 0.0;  ///< clearance at the onset record [m] (< 0)
  double min_clearance = 0.0;    ///< smallest clearance over the contact [m]

  /// When it ended [s]: the end of its last record's step, start_time + duration (the last
  /// record's time for a contact still open at the end of the trace).
  [[nodiscard]] double end_time() const noexcept { return start_time + duration; }
};

struct ContactMetrics {
  /// Every contact, by onset record; within a record obstacles, pedestrians, each by index,
  /// then the user.
  std::vector<Contact> contacts;
  /// Contacts with pedestrians per cause (index: ContactCause).
  std::array<int, kNumContactCauses> pedestrian_by_cause{};
  int user = 0;      ///< contacts with the user (any cause)
  int obstacle = 0;  ///< contacts with obstacles (each obstacle's counted on its own)
  /// Contacts the robot caused: obstacle contacts and robot_moved_into contacts with a
  /// pedestrian or the user. Zero is half of the summary's `success`.
  int robot_caused = 0;
};

/// Finds and classes the contacts; the pedestrians at step k are people->step(k) (null: none).
/// Throws cbfstl::Error for invalid settings or a record whose steps do not match the trace.
[[nodiscard]] ContactMetrics find_contacts(std::span<const TraceRecord> trace, const World& world,
                                           const CrowdRecord* people,
                                           const MetricsSettings& settings);

}  // namespace cbfstl::sim

// Warnings about a loaded scenario: values that are valid but probably not what the file
// means (docs/scenario.md, "Warnings"). Each names the file position, the field and the value,
// and says what will happen, so that a user learns it before the run rather than from it.

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cbfstl/cbf/field_of_view.hpp"
#include "cbfstl/sim/detection.hpp"
#include "cbfstl/sim/user_view.hpp"
#include "common/number_format.hpp"
#include "io/scenario/yaml_sections.hpp"

namespace cbfstl::io::internal {
namespace {

using cbfstl::internal::format_number;
using cbfstl::internal::format_point;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string people(std::size_t n) {
  return n == 1 ? "1 person is" : std::to_string(n) + " people are";
}

// The first of `paths` the file writes (its position), else undefined (the file's name).
YAML::Node first_recorded(const YamlContext& context, std::initializer_list<std::string> paths) {
  for (const std::string& path : paths) {
    const YAML::Node node = context.recorded(path);
    if (node.IsDefined()) return node;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

void warn_robot_start(YamlContext& context, const Scenario& scenario) {
  const Eigen::Vector2d p = scenario.robot.initial.head<2>();
  const YAML::Node at = first_recorded(context, {"robot.initial", "robot"});
  const double robot_radius = scenario.controller.robot_radius;
  const double margin = scenario.controller.obstacles.safety_margin;
  const sim::World::NearestObstacle nearest = scenario.world.nearest_obstacle(p);
  const std::string name = nearest.index >= 0 ? scenario.world.obstacle_name(nearest.index) : "";
  const std::string value = format_point(p);
  if (nearest.distance < 0.0) {
    context.warn(
        at, "robot.initial", value,
        "the robot starts with its centre inside " + name + ": the run starts in collision");
  } else if (nearest.distance < robot_radius) {
    context.warn(at, "robot.initial", value,
                 "the robot starts " + format_number(nearest.distance) + " m from " + name +
                     ", less than its radius " + format_number(robot_radius) +
                     " m (controller.robot_radius): the run starts in collision");
  } else if (nearest.distance < robot_radius + margin) {
    context.warn(at, "robot.initial", value,
                 "the robot starts " + format_number(nearest.distance) + " m from " + name +
                     ", within its radius + safety margin " + format_number(robot_radius + margin) +
                     " m (controller.robot_radius + controller.obstacles.safety_margin): the "
                     "obstacle barrier starts negative and the controller first moves the robot "
                     "away");
  }

  const double user_radius = scenario.user.follower.radius;
  const Eigen::Vector2d user = scenario.user.initial.position;
  const double gap = (user - p).norm();
  if (gap < robot_radius + user_radius) {
    context.warn(
        first_recorded(context, {"user.initial", "user.follower", "robot.initial", "user"}),
        "user.initial", format_point(user),
        "the user starts " + format_number(gap) + " m from the robot's centre, " +
            "closer than the robot's and the user's radii " + format_number(robot_radius) + " + " +
            format_number(user_radius) +
            " m (controller.robot_radius + user.follower.radius): the run starts with the robot "
            "on the user");
  }
}

// A user detected at the first step (sim::Detector, its sector too) but outside the FOV: its rows
// start violated, so the run starts relaxed and, with the view required over the guiding phase, out
// of view.
void warn_user_start_out_of_view(YamlContext& context, const Scenario& scenario) {
  const control::ControllerSettings& controller = scenario.controller;
  const Eigen::Vector2d p = scenario.robot.initial.head<2>();
  const Eigen::Vector2d position = scenario.user.initial.position;
  if (!controller.enable_fov ||
      !sim::Detector(scenario.user.detection).detectable(scenario.robot.initial, position)) {
    return;
  }
  const double distance = (position - p).norm();
  const cbf::User user{position, Eigen::Vector2d::Zero(), scenario.user.follower.radius};
  cbf::TermInput input;
  input.x = scenario.robot.initial;
  input.user = &user;
  std::array<cbf::BarrierSample, 4> rows{};
  if (cbf::FieldOfViewTerm(controller.fov).write(input, rows) < 2) return;
  const cbf::FieldOfViewSettings& fov = controller.fov;
  std::string why;
  switch (sim::user_view(rows[0].h, rows[1].h, distance, sim::view_band(fov))) {
    case sim::UserView::kInView:
      return;
    case sim::UserView::kTooClose:
      why = format_number(distance) +
            " m from the robot, nearer than controller.fov.min_distance " +
            format_number(fov.min_distance) + " m";
      break;
    case sim::UserView::kTooFar:
      why = format_number(distance) + " m from the robot, beyond controller.fov.max_distance " +
            format_number(fov.max_distance) + " m";
      break;
    case sim::UserView::kOutsideSector: {
      const Eigen::Vector2d q = cbf::FieldOfViewTerm::relative_position(input.x, position);
      const double degrees = 180.0 / std::numbers::pi;
      why = "at bearing " + format_number(std::atan2(q.y(), q.x()) * degrees) +
            " deg in the robot's frame, outside the sector " +
            format_number(fov.bearing * degrees) + " +- " +
            format_number(0.5 * fov.width * degrees) +
            " deg (controller.fov.bearing, controller.fov.width)";
      break;
    }
  }
  context.warn(first_recorded(context, {"user.initial", "user.follower", "robot.initial", "user"}),
               "user.initial", format_point(position),
               "the user starts outside the robot's field of view, " + why +
                   ": the FOV rows start violated and the run starts relaxed until the robot has "
                   "the user in view");
}

// The track files' people present at no time of the run [0, sim.duration].
void warn_tracks_outside_the_run(YamlContext& context, const Scenario& scenario) {
  const std::vector<sim::TrackPedestrian>& tracks = scenario.crowd.tracks();
  const double end = scenario.runner.duration;
  std::size_t first = 0;
  for (std::size_t i = 0; i < scenario.track_sources.size(); ++i) {
    const TrackSource& source = scenario.track_sources[i];
    const std::size_t count = static_cast<std::size_t>(source.num_pedestrians);
    double from = kInf;
    double to = -kInf;
    for (std::size_t k = first; k < first + count && k < tracks.size(); ++k) {
      from = std::min(from, tracks[k].start_time());
      to = std::max(to, tracks[k].end_time());
    }
    first += count;
    if (count == 0 || (to >= 0.0 && from <= end)) continue;
    const std::string path = "pedestrians.tracks[" + std::to_string(i) + "]";
    context.warn(
        first_recorded(context, {path + ".time_offset", path}), path + ".time_offset",
        format_number(source.settings.time_offset),
        "its " + people(count) + " present from t = " + format_number(from) + " s to " +
            format_number(to) + " s, " +
            (from > end ? "after the run ends at t = " + format_number(end) + " s (sim.duration)"
                        : std::string("before the run starts at t = 0")) +
            ": nobody from this file appears (time_offset = -window_start starts the "
            "window at t = 0)");
  }
}

void warn_sampling_period(YamlContext& context, const Scenario& scenario) {
  const double sampling = scenario.controller.sampling_period;
  const double period = scenario.runner.period;
  if (sampling > 0.0 && sampling < period) {
    context.warn(first_recorded(context, {"controller.sampling_period"}),
                 "controller.sampling_period", format_number(sampling),
                 "shorter than the hold period sim.period = " + format_number(period) +
                     " s: the sampled-data margin is sized for a faster loop than the simulated "
                     "one, so the hard rows may dip below 0 between samples");
  }
}

int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return (cross > 0.0) - (cross < 0.0);
}

// p on the segment ab, given that it is on its line.
bool within(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// The closed segments ab and cd share a point.
bool touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
           const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

std::string edge_name(std::size_t i, std::size_t n) {
  return std::to_string(i) + "-" + std::to_string((i + 1) % n);
}

}  // namespace

void warn_if_not_simple(YamlContext& context, const YAML::Node& at, const std::string& path,
                        const std::vector<Eigen::Vector2d>& vertices) {
  const std::size_t n = vertices.size();
  if (n < 3) return;  // World::add_region refuses it
  const auto edge = [&](std::size_t i) {
    return std::pair<const Eigen::Vector2d&, const Eigen::Vector2d&>(vertices[i],
                                                                     vertices[(i + 1) % n]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    // Consecutive edges share a vertex: they fail only by folding back along each other.
    const auto [a, b] = edge(i);
    const Eigen::Vector2d& c = vertices[(i + 2) % n];
    if (orientation(a, b, c) == 0 && (a - b).dot(c - b) > 0.0) {
      context.warn(at, path, describe(at),
                   "edges " + edge_name(i, n) + " and " + edge_name((i + 1) % n, n) +
                       " fold back along each other: not a simple polygon, so inside and "
                       "outside follow the even-odd rule (docs/scenario.md)");
      return;
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // consecutive around the end
      const auto [c0, d0] = edge(j);
      if (touch(a, b, c0, d0)) {
        context.warn(at, path, describe(at),
                     "edges " + edge_name(i, n) + " and " + edge_name(j, n) +
                         " cross or touch: not a simple polygon, so inside and outside follow "
                         "the even-odd rule (where it overlaps itself counts as outside)");
        return;
      }
    }
  }
}

void warn_if_window_empty(YamlContext& context, const std::string& path,
                          const TrackSource& source) {
  if (source.num_pedestrians > 0) return;
  TrackFileSettings whole = source.settings;
  whole.window_start = -kInf;
  whole.window_end = kInf;
  whole.time_offset = 0.0;
  whole.max_people = 0;
  std::vector<sim::TrackPedestrian> everyone;
  try {
    everyone = read_tracks(source.file, whole);
  } catch (const Error&) {
    return;  // it was read once already; nothing to add
  }
  const TrackFileSettings& s = source.settings;
  if (everyone.empty()) {
    context.warn(first_recorded(context, {path + ".file", path}), path + ".file",
                 source.file.string(), "the track file has nobody in it");
    return;
  }
  double from = kInf;
  double to = -kInf;
  for (const sim::TrackPedestrian& track : everyone) {
    from = std::min(from, track.start_time());
    to = std::max(to, track.end_time());
  }
  const bool start_written = context.recorded(path + ".window_start").IsDefined();
  const std::string field = start_written ? "window_start" : "window_end";
  context.warn(first_recorded(context, {path + "." + field, path}), path + "." + field,
               format_number(field == "window_start" ? s.window_start : s.window_end),
               "nobody in the window [" + format_number(s.window_start) + ", " +
                   format_number(s.window_end) + "] s of file time (frame_id * frame_period): " +
                   "the file's " + people(everyone.size()) + " seen from " + format_number(from) +
                   " s to " + format_number(to) + " s");
}

void add_scenario_warnings(YamlContext& context, const Scenario& scenario) {
  warn_robot_start(context, scenario);
  warn_user_start_out_of_view(context, scenario);
  warn_tracks_outside_the_run(context, scenario);
  warn_sampling_period(context, scenario);
}

}  // namespace cbfstl::io::internal

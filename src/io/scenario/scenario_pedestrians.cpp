// `pedestrians:`: scripted walkers (waypoints or constant velocity), replayed track files and
// the model that moves them (replay, social_force, reactive_replay).

#include <limits>
#include <utility>

#include "io/scenario/yaml_sections.hpp"

namespace cbfstl::io::internal {
namespace {

// `[x, y]` (the entry's speed), `[x, y, speed]` or `{x: , y: , speed: }`.
sim::Waypoint read_waypoint(YamlContext& context, const YAML::Node& node, const std::string& path,
                            double default_speed) {
  sim::Waypoint waypoint;
  waypoint.speed = default_speed;
  if (node.IsSequence() && node.size() == 3) {
    waypoint.position = {read_number(context, node[0], path + "[0]"),
                         read_number(context, node[1], path + "[1]")};
    waypoint.speed = read_number(context, node[2], path + "[2]");
    context.record(path + ".speed", node[2]);
    return waypoint;
  }
  if (node.IsMap()) {
    MapReader map(context, node, path);
    const YAML::Node x = map.get("x");
    const YAML::Node y = map.get("y");
    map.field("speed", waypoint.speed);
    map.finish();
    if (!x.IsDefined() || !y.IsDefined()) {
      context.fail(node, path, "expected a waypoint {x: , y: , speed: }");
    }
    waypoint.position = {read_number(context, x, map.path_of("x")),
                         read_number(context, y, map.path_of("y"))};
    return waypoint;
  }
  if (!node.IsSequence()) {
    context.fail(node, path, "expected a waypoint [x, y], [x, y, speed] or {x: , y: , speed: }");
  }
  waypoint.position = read_point(context, node, path);
  return waypoint;
}

sim::ScriptedPedestrian read_scripted(YamlContext& context, const YAML::Node& node,
                                      const std::string& path) {
  if (!node.IsMap()) context.fail(node, path, "expected a map (waypoints: or velocity:)");
  MapReader map(context, node, path);
  double radius = sim::ScriptedPedestrianSettings{}.radius;
  double start_time = 0.0;
  double end_time = std::numeric_limits<double>::infinity();
  double speed = sim::Waypoint{}.speed;
  map.field("radius", radius);
  map.field("start_time", start_time);
  map.field("end_time", end_time);
  map.field("speed", speed);
  sim::EndBehavior at_end = sim::EndBehavior::kStand;
  map.choice("at_end", at_end, kEndBehaviorNames);
  const YAML::Node waypoints = map.get("waypoints");
  const YAML::Node position = map.get("position");
  const YAML::Node velocity = map.get("velocity");
  map.finish();
  // Library errors (validate()) are re-thrown at the walker's position.
  const auto guarded = [&](const auto& make) {
    try {
      return make();
    } catch (const SettingError& e) {
      // constant_velocity() names the walker `constant_velocity`: the file calls it `path`.
      const std::string own = "constant_velocity";
      std::string field = e.field();
      if (field.starts_with(own)) field = path + field.substr(own.size());
      context.rethrow(SettingError(field, e.value(), e.rule()), path, node);
    } catch (const Error& e) {
      context.rethrow(e, path, node);
    }
  };
  if (velocity.IsDefined()) {
    if (waypoints.IsDefined()) {
      context.fail_at(node, path + ": give either waypoints or position + velocity");
    }
    if (!position.IsDefined()) context.fail_at(node, path + ": missing key 'position'");
    if (map.has("at_end") || map.has("speed")) {
      context.fail_at(node,
                      path + ": at_end and speed apply to waypoints, not to a constant velocity");
    }
    const Eigen::Vector2d p0 = read_point(context, position, map.path_of("position"));
    const Eigen::Vector2d v = read_point(context, velocity, map.path_of("velocity"));
    return guarded([&] {
      return sim::ScriptedPedestrian::constant_velocity(p0, v, radius, start_time, end_time);
    });
  }
  if (position.IsDefined()) context.fail_at(node, path + ": missing key 'velocity'");
  if (!waypoints.IsDefined()) {
    context.fail_at(node, path + ": missing key 'waypoints' (or position + velocity)");
  }
  if (!waypoints.IsSequence()) {
    context.fail(waypoints, map.path_of("waypoints"), "expected a list of waypoints");
  }
  sim::ScriptedPedestrianSettings settings;
  settings.radius = radius;
  settings.start_time = start_time;
  settings.end_time = end_time;
  settings.at_end = at_end;
  for_each_item(context, waypoints, map.path_of("waypoints"),
                [&](const YAML::Node& item, const std::string& item_path, std::size_t) {
                  settings.waypoints.push_back(read_waypoint(context, item, item_path, speed));
                });
  return guarded([&] { return sim::ScriptedPedestrian(std::move(settings), path); });
}

TrackSource read_track_source(YamlContext& context, const YAML::Node& node,
                              const std::string& path) {
  if (!node.IsMap()) context.fail(node, path, "expected a map with a key 'file'");
  MapReader map(context, node, path);
  TrackSource source;
  TrackFileSettings& s = source.settings;
  const YAML::Node file = map.get("file");
  map.field("frame_period", s.frame_period);
  const YAML::Node offset = map.get("offset");
  if (offset.IsDefined()) s.offset = read_point(context, offset, map.path_of("offset"));
  map.angle("rotation", s.rotation);
  map.field("window_start", s.window_start);
  map.field("window_end", s.window_end);
  map.field("time_offset", s.time_offset);
  map.field("max_people", s.max_people);
  map.field("radius", s.radius);
  map.finish();
  if (!file.IsDefined()) context.fail_at(node, path + ": missing key 'file'");
  const std::string written = read_string(context, file, map.path_of("file"));
  source.file = resolve(context.directory_of(file), written);
  try {
    s.validate(path);
  } catch (const Error& e) {
    context.rethrow(e, path, node);
  }
  return source;
}

}  // namespace

void read_pedestrians(YamlContext& context, const YAML::Node& node, Scenario& scenario) {
  MapReader map(context, node, "pedestrians");
  std::vector<sim::ScriptedPedestrian> scripted;
  for_each_item(context, map.get("scripted"), map.path_of("scripted"),
                [&](const YAML::Node& item, const std::string& path, std::size_t) {
                  scripted.push_back(read_scripted(context, item, path));
                });
  std::vector<sim::TrackPedestrian> tracks;
  for_each_item(context, map.get("tracks"), map.path_of("tracks"),
                [&](const YAML::Node& item, const std::string& path, std::size_t) {
                  TrackSource source = read_track_source(context, item, path);
                  std::vector<sim::TrackPedestrian> loaded;
                  try {
                    loaded = read_tracks(source.file, source.settings);
                  } catch (const Error& e) {
                    context.fail_at(item["file"],
                                    path + ".file = " + describe(item["file"]) + ": " + e.what());
                  }
                  source.num_pedestrians = static_cast<int>(loaded.size());
                  warn_if_window_empty(context, path, source);
                  for (sim::TrackPedestrian& track : loaded) tracks.push_back(std::move(track));
                  scenario.track_sources.push_back(std::move(source));
                });
  sim::CrowdMotionSettings& motion = scenario.crowd_motion;
  map.choice("model", motion.model, kPedestrianModelNames);
  map.section("social_force", motion.social_force);
  map.section("reactive_replay", motion.reactive_replay);
  map.finish();
  // Both sections are checked whichever model is chosen, like robot.omni3 and
  // robot.single_integrator.
  try {
    motion.validate();
  } catch (const Error& e) {
    context.rethrow(e, "pedestrians", map.position());
  }
  // `none` is the same scenario without its people: the lists are read and checked as
  // written (so that a grid over the model varies only the crowd), then left out.
  if (motion.model == sim::PedestrianModel::kNone) {
    scripted.clear();
    tracks.clear();
  }
  scenario.crowd = sim::Crowd(std::move(scripted), std::move(tracks));
}

}  // namespace cbfstl::io::internal
